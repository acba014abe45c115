#pragma once
// spec: EQ-2.3, EQ-2.4, ALG-euler-from-rotation (spec/2.2-frames.md)
// Rotations in the project convention (spec/conventions.md): active matrices, R_b_from_s maps
// s-coordinates to b-coordinates. The passive matrices printed in eq. 2.3 are in printed_forms.hpp.

#include "fovx/geometry/types.hpp"

namespace fovx {

/// Active rotation by phi_rad = Φ about the x axis (the transpose of eq. 2.3's printed R_x(Φ); ERR-2.2).
/// spec: EQ-2.3
Mat3 rotation_x(double phi_rad);
/// Active rotation by theta_rad = Θ about the y axis (the transpose of eq. 2.3's printed R_y(Θ); ERR-2.2).
/// spec: EQ-2.3
Mat3 rotation_y(double theta_rad);
/// Active rotation by psi_rad = Ψ about the z axis (the transpose of eq. 2.3's printed R_z(Ψ); ERR-2.2).
/// spec: EQ-2.3
Mat3 rotation_z(double psi_rad);

/// R_b_from_s = R_z(Ψ)·R_y(Θ)·R_x(Φ) for the intrinsic z-y'-x'' sequence (ERR-2.2).
/// spec: EQ-2.4
Mat3 rotation_b_from_s(const EulerAngles& euler);

/// Euler angles of a rotation; gimbal_lock is set when |cos Θ| is too small to separate Φ from Ψ.
struct EulerDecomposition {
  EulerAngles euler;
  bool gimbal_lock = false;
};

/// |cos Θ| below which Φ and Ψ are no longer separable; Φ is then reported as 0.
inline constexpr double kGimbalLockCosTheta = 1e-10;

/// Inverse of EQ-2.4: Φ, Ψ in (−π, π], Θ in [−π/2, π/2]; in gimbal lock Φ = 0 and Ψ carries the rotation.
/// spec: ALG-euler-from-rotation
EulerDecomposition euler_from_rotation(const Mat3& R_b_from_s);

}  // namespace fovx
