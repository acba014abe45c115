#pragma once
// spec/conventions.md, "ROS frames (REP-103)": our frames against ROS's, for results that ROS tools read
// and for ROS bags (docs/rosbag.md). A ROS camera's optical frame (x right, y down, z forward) is our c
// itself; a ROS laser frame (x forward along the main viewing axis, y left, z up, scanning in its x–y
// plane) is turned against our l; ROS's body frame base_link is forward-left-up (FLU) where our b is
// forward-right-down, and its world frame is East-North-Up (ENU) where our o is North-East-Down.

#include <Eigen/Geometry>

#include "fovx/geometry/pose_extrapolation.hpp"
#include "fovx/geometry/types.hpp"

namespace fovx {

/// R_l_from_rl: a vector in a ROS laser frame rl written in our l (x_rl = z_l, y_rl = −x_l, z_rl = −y_l).
Mat3 rotation_l_from_ros_laser();

/// R_enu_from_ned: a vector of o written in ROS's ENU world frame (x_enu = y_o, y_enu = x_o,
/// z_enu = −z_o). The matrix is its own inverse.
Mat3 rotation_enu_from_ned();

/// R_b_from_flu: a vector of ROS's base_link (forward, left, up) written in our b (forward, right, down):
/// diag(1, −1, −1), its own inverse.
Mat3 rotation_b_from_ros_body();

/// Standard gravity g₀ (m/s²), along o's down axis in the specific force of ros_navigation_from_solution.
inline constexpr double kStandardGravity_m_s2 = 9.80665;

/// One navigation solution as the ROS messages of a bag carry it (docs/rosbag.md), the position apart.
struct RosNavigationState {
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< base_link in ENU (sensor_msgs/Imu)
  Vec3 angular_velocity_rad_s = Vec3::Zero();                       ///< body rates about base_link's axes (Imu)
  Vec3 linear_acceleration_m_s2 = Vec3::Zero();                     ///< specific force in base_link, REP-145 (Imu)
  Vec3 velocity_enu_m_s = Vec3::Zero();                             ///< the velocity in ENU (geometry_msgs/TwistStamped)
};

/// The attitude, body rates, specific force f_b = R_b_from_o·(a_o − g₀·e_down) and velocity of a
/// solution in ROS's frames; the Euler-angle rates become body rates by ALG-attitude-body-rates.
RosNavigationState ros_navigation_from_solution(const NavigationSolution& solution);

/// The inverse: the solution valid at t_nav_s at position t_o_b_m. The orientation must be finite and
/// of unit length within 1e-6 (an InvalidArgument names orientation); an attitude within
/// kGimbalLockCosTheta of Θ = ±π/2 has no Euler-angle rates (an InvalidArgument names theta_rad).
NavigationSolution solution_from_ros_navigation(const RosNavigationState& ros, double t_nav_s, const Vec3& t_o_b_m);

}  // namespace fovx
