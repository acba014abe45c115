#include "fovx/geometry/pose_extrapolation.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/geometry/rotation.hpp"

namespace fovx {
void require_finite_navigation(const NavigationSolution& nav, std::string_view prefix) {
  require_finite(nav.t_nav_s, prefix, "t_nav_s");
  require_finite(nav.t_o_b_m, prefix, "t_o_b_m");
  require_finite(nav.v_o_b_m_s, prefix, "v_o_b_m_s");
  require_finite(nav.a_o_b_m_s2, prefix, "a_o_b_m_s2");
  require_finite(nav.euler.phi_rad, prefix, "phi_rad");
  require_finite(nav.euler.theta_rad, prefix, "theta_rad");
  require_finite(nav.euler.psi_rad, prefix, "psi_rad");
  require_finite(nav.euler_rates.phi_rad_s, prefix, "phi_rate_rad_s");
  require_finite(nav.euler_rates.theta_rad_s, prefix, "theta_rate_rad_s");
  require_finite(nav.euler_rates.psi_rad_s, prefix, "psi_rate_rad_s");
}

PoseAtTime pose_extrapolated(const NavigationSolution& nav, double t_s) {
  require_finite_navigation(nav);
  require_finite(t_s, "t_s");
  const double dt = t_s - nav.t_nav_s;
  if (dt < 0.0) throw InvalidArgument("t_s", "lies before the navigation solution's validity time t_nav_s");
  PoseAtTime pose;
  pose.t_o_b_m = nav.t_o_b_m + dt * nav.v_o_b_m_s + 0.5 * dt * dt * nav.a_o_b_m_s2;
  pose.euler.phi_rad = nav.euler.phi_rad + dt * nav.euler_rates.phi_rad_s;
  pose.euler.theta_rad = nav.euler.theta_rad + dt * nav.euler_rates.theta_rad_s;
  pose.euler.psi_rad = nav.euler.psi_rad + dt * nav.euler_rates.psi_rad_s;
  // Finite inputs can still overflow: Δt² alone does beyond 1.3e154 s.
  const bool finite = pose.t_o_b_m.allFinite() && std::isfinite(pose.euler.phi_rad) && std::isfinite(pose.euler.theta_rad) &&
                      std::isfinite(pose.euler.psi_rad);
  if (!finite) {
    throw InvalidArgument("t_s",
                          "lies so far after t_nav_s that the pose extrapolated with the velocity, acceleration "
                          "and rates of the solution overflows");
  }
  return pose;
}

Mat4 transform_o_from_b(const PoseAtTime& pose) { return homogeneous_transform(rotation_b_from_s(pose.euler), pose.t_o_b_m); }

EulerRates euler_rates_from_body_rates(const EulerAngles& euler, const Vec3& omega_b_rad_s) {
  require_finite(euler.phi_rad, "phi_rad");
  require_finite(euler.theta_rad, "theta_rad");
  require_finite(euler.psi_rad, "psi_rad");
  require_finite(omega_b_rad_s, "omega_b_rad_s");
  const double cos_theta = std::cos(euler.theta_rad);
  if (std::abs(cos_theta) < kGimbalLockCosTheta) {
    throw InvalidArgument("theta_rad", "is at ±π/2 (gimbal lock): Euler-angle rates are undefined there");
  }
  const double p = omega_b_rad_s.x(), q = omega_b_rad_s.y(), r = omega_b_rad_s.z();
  const double s_phi = std::sin(euler.phi_rad), c_phi = std::cos(euler.phi_rad);
  const double q_r_vertical = q * s_phi + r * c_phi;
  return EulerRates{p + q_r_vertical * std::tan(euler.theta_rad), q * c_phi - r * s_phi, q_r_vertical / cos_theta};
}

Vec3 body_rates_from_euler_rates(const EulerAngles& euler, const EulerRates& rates) {
  require_finite(euler.phi_rad, "phi_rad");
  require_finite(euler.theta_rad, "theta_rad");
  require_finite(euler.psi_rad, "psi_rad");
  require_finite(rates.phi_rad_s, "phi_rate_rad_s");
  require_finite(rates.theta_rad_s, "theta_rate_rad_s");
  require_finite(rates.psi_rad_s, "psi_rate_rad_s");
  const double s_phi = std::sin(euler.phi_rad), c_phi = std::cos(euler.phi_rad);
  const double s_theta = std::sin(euler.theta_rad), c_theta = std::cos(euler.theta_rad);
  return Vec3(rates.phi_rad_s - rates.psi_rad_s * s_theta, rates.theta_rad_s * c_phi + rates.psi_rad_s * s_phi * c_theta,
              -rates.theta_rad_s * s_phi + rates.psi_rad_s * c_phi * c_theta);
}

Mat3 attitude_extrapolated_body_rates(const Mat3& R_o_from_b, const Vec3& omega_b_rad_s, double dt_s) {
  require_rotation(R_o_from_b, "R_o_from_b");
  require_finite(omega_b_rad_s, "omega_b_rad_s");
  require_non_negative(dt_s, "dt_s");
  const Vec3 rotation_vector = omega_b_rad_s * dt_s;
  const double angle_rad = rotation_vector.norm();
  if (angle_rad == 0.0) return R_o_from_b;
  return R_o_from_b * Eigen::AngleAxisd(angle_rad, rotation_vector / angle_rad).toRotationMatrix();
}

}  // namespace fovx
