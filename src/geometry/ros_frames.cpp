#include "fovx/geometry/ros_frames.hpp"

#include <cmath>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/core/text_table.hpp"
#include "fovx/geometry/rotation.hpp"

namespace fovx {

Mat3 rotation_l_from_ros_laser() {
  Mat3 R;
  // The columns are rl's axes in l: forward is l's viewing axis z, left is −x (l's x points right),
  // up is −y (l's y points down).
  R << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  return R;
}

Mat3 rotation_enu_from_ned() {
  Mat3 R;
  R << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  return R;
}

Mat3 rotation_b_from_ros_body() { return Vec3(1.0, -1.0, -1.0).asDiagonal(); }

namespace {

Vec3 gravity_o() { return Vec3(0.0, 0.0, kStandardGravity_m_s2); }

}  // namespace

RosNavigationState ros_navigation_from_solution(const NavigationSolution& solution) {
  require_finite_navigation(solution);
  const Mat3 R_o_from_b = rotation_b_from_s(solution.euler);
  const Mat3 R_flu_from_b = rotation_b_from_ros_body();
  RosNavigationState ros;
  ros.orientation = Eigen::Quaterniond(rotation_enu_from_ned() * R_o_from_b * rotation_b_from_ros_body());
  ros.angular_velocity_rad_s = R_flu_from_b * body_rates_from_euler_rates(solution.euler, solution.euler_rates);
  ros.linear_acceleration_m_s2 = R_flu_from_b * R_o_from_b.transpose() * (solution.a_o_b_m_s2 - gravity_o());
  ros.velocity_enu_m_s = rotation_enu_from_ned() * solution.v_o_b_m_s;
  return ros;
}

NavigationSolution solution_from_ros_navigation(const RosNavigationState& ros, double t_nav_s, const Vec3& t_o_b_m) {
  require_finite(ros.orientation.coeffs(), "orientation");
  if (std::abs(ros.orientation.norm() - 1.0) > 1e-6) {
    throw InvalidArgument("orientation", "is not a unit quaternion (norm " + format_number(ros.orientation.norm(), 6) + ")");
  }
  require_finite(ros.angular_velocity_rad_s, "angular_velocity_rad_s");
  require_finite(ros.linear_acceleration_m_s2, "linear_acceleration_m_s2");
  require_finite(ros.velocity_enu_m_s, "velocity_enu_m_s");
  const Mat3 R_enu_from_flu = ros.orientation.normalized().toRotationMatrix();
  const Mat3 R_o_from_b = rotation_enu_from_ned() * R_enu_from_flu * rotation_b_from_ros_body();
  NavigationSolution s;
  s.t_nav_s = t_nav_s;
  s.t_o_b_m = t_o_b_m;
  s.euler = euler_from_rotation(R_o_from_b).euler;
  s.euler_rates = euler_rates_from_body_rates(s.euler, rotation_b_from_ros_body() * ros.angular_velocity_rad_s);
  s.a_o_b_m_s2 = R_o_from_b * rotation_b_from_ros_body() * ros.linear_acceleration_m_s2 + gravity_o();
  s.v_o_b_m_s = rotation_enu_from_ned() * ros.velocity_enu_m_s;
  return s;
}

}  // namespace fovx
