#pragma once
// spec: EQ-2.13, ALG-attitude-body-rates (spec/2.2-frames.md)
// The navigation filter's solution is valid at t_nav and is used for a measurement at t_s ≥ t_nav.

#include <string_view>

#include "fovx/geometry/types.hpp"

namespace fovx {

/// One navigation solution: the pose of b in o and its derivatives, valid at t_nav_s.
struct NavigationSolution {
  double t_nav_s = 0.0;            ///< validity time on the synchronised system clock
  Vec3 t_o_b_m = Vec3::Zero();     ///< position of b's origin in o
  Vec3 v_o_b_m_s = Vec3::Zero();   ///< its first time derivative in o
  Vec3 a_o_b_m_s2 = Vec3::Zero();  ///< its second time derivative in o
  EulerAngles euler;               ///< attitude of b relative to o (R_o_from_b by EQ-2.4)
  EulerRates euler_rates;          ///< d/dt of euler (not body rates; ERR-2.6)
};

/// The pose of b in o at one instant.
struct PoseAtTime {
  Vec3 t_o_b_m = Vec3::Zero();
  EulerAngles euler;
};

/// Rejects a solution with a non-finite field that eq. 2.13 reads, naming prefix + the field
/// ("navigation[3].v_o_b_m_s" for prefix "navigation[3]."); the name is built only on failure.
/// spec: EQ-2.13
void require_finite_navigation(const NavigationSolution& nav, std::string_view prefix = {});

/// Eq. 2.13: position to second order, Euler angles to first order in Δt = t_s − t_nav ≥ 0. An InvalidArgument
/// names t_s when it lies before t_nav_s, or so far after it that the extrapolated pose overflows.
/// spec: EQ-2.13
PoseAtTime pose_extrapolated(const NavigationSolution& nav, double t_s);

/// T_o_from_b of a pose (EQ-2.4 for the rotation, EQ-2.5 for the layout).
/// spec: EQ-2.13
Mat4 transform_o_from_b(const PoseAtTime& pose);

/// Euler-angle rates that the body rates ω_b = (p, q, r) produce at the given attitude.
/// Undefined at Θ = ±π/2: within kGimbalLockCosTheta an InvalidArgument names theta_rad.
/// spec: ALG-attitude-body-rates
EulerRates euler_rates_from_body_rates(const EulerAngles& euler, const Vec3& omega_b_rad_s);

/// Body rates ω_b = (p, q, r) that the Euler-angle rates give at the given attitude: the inverse of
/// euler_rates_from_body_rates, defined at every attitude.
/// spec: ALG-attitude-body-rates
Vec3 body_rates_from_euler_rates(const EulerAngles& euler, const EulerRates& rates);

/// R_o_from_b(t_nav + Δt) = R_o_from_b(t_nav)·exp([ω_b]×·Δt): exact for a constant body rate.
/// spec: ALG-attitude-body-rates
Mat3 attitude_extrapolated_body_rates(const Mat3& R_o_from_b, const Vec3& omega_b_rad_s, double dt_s);

}  // namespace fovx
