#include "fovx/geometry/rotation.hpp"

#include <cmath>
#include <numbers>

#include "fovx/core/require.hpp"

namespace fovx {
namespace {

// atan2 returns −π for a −0.0 numerator; the spec's domain is (−π, π].
double in_half_open_pi_range(double angle_rad) { return angle_rad == -std::numbers::pi ? std::numbers::pi : angle_rad; }

}  // namespace

Mat3 rotation_x(double phi_rad) {
  require_finite(phi_rad, "phi_rad");
  const double c = std::cos(phi_rad), s = std::sin(phi_rad);
  Mat3 R;
  R << 1, 0, 0, 0, c, -s, 0, s, c;
  return R;
}

Mat3 rotation_y(double theta_rad) {
  require_finite(theta_rad, "theta_rad");
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  Mat3 R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}

Mat3 rotation_z(double psi_rad) {
  require_finite(psi_rad, "psi_rad");
  const double c = std::cos(psi_rad), s = std::sin(psi_rad);
  Mat3 R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

Mat3 rotation_b_from_s(const EulerAngles& euler) {
  require_finite(euler.phi_rad, "phi_rad");
  require_finite(euler.theta_rad, "theta_rad");
  require_finite(euler.psi_rad, "psi_rad");
  return rotation_z(euler.psi_rad) * rotation_y(euler.theta_rad) * rotation_x(euler.phi_rad);
}

EulerDecomposition euler_from_rotation(const Mat3& R_b_from_s) {
  require_rotation(R_b_from_s, "R_b_from_s");
  const Mat3& R = R_b_from_s;
  const double cos_theta = std::hypot(R(0, 0), R(1, 0));
  EulerDecomposition out;
  out.euler.theta_rad = std::atan2(-R(2, 0), cos_theta);
  out.gimbal_lock = cos_theta < kGimbalLockCosTheta;
  if (out.gimbal_lock) {
    // With Θ = ±π/2 only Ψ ∓ Φ is observable; putting it all into Ψ keeps the rotation exact.
    out.euler.phi_rad = 0.0;
    out.euler.psi_rad = in_half_open_pi_range(std::atan2(-R(0, 1), R(1, 1)));
  } else {
    out.euler.phi_rad = in_half_open_pi_range(std::atan2(R(2, 1), R(2, 2)));
    out.euler.psi_rad = in_half_open_pi_range(std::atan2(R(1, 0), R(0, 0)));
  }
  return out;
}

}  // namespace fovx
