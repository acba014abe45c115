#pragma once
// spec: spec/2.2-frames.md — the vocabulary shared by the geometry functions.
// Frame names follow spec/conventions.md: T_a_from_b maps coordinates in frame b to frame a.

#include "fovx/core/vector_types.hpp"

namespace fovx {

/// Attitude of frame s relative to frame b in the z-y'-x'' sequence (yaw Ψ, then pitch Θ, then roll Φ).
struct EulerAngles {
  double phi_rad = 0.0;    ///< roll Φ, about the twice-rotated x'' axis
  double theta_rad = 0.0;  ///< pitch Θ, about the once-rotated y' axis
  double psi_rad = 0.0;    ///< yaw Ψ, about the original z axis
};

/// Time derivatives of EulerAngles; not the body rates (see ERR-2.6).
struct EulerRates {
  double phi_rad_s = 0.0;
  double theta_rad_s = 0.0;
  double psi_rad_s = 0.0;
};

}  // namespace fovx
