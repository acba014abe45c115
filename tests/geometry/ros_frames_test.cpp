// Our l against a ROS laser frame (spec/conventions.md, "ROS frames (REP-103)").
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "fovx/core/require.hpp"
#include "fovx/geometry/ros_frames.hpp"
#include "fovx/geometry/rotation.hpp"
#include "fovx/sensors/scan_geometry.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;

TEST_CASE("a ROS laser's forward, left and up are l's z, −x and −y, by a proper rotation", "[conventions][analytic]") {
  const Mat3 R = rotation_l_from_ros_laser();
  CHECK_NOTHROW(require_rotation(R, "R_l_from_rl"));
  CHECK(R * Vec3::UnitX() == Vec3::UnitZ());
  CHECK(R * Vec3::UnitY() == -Vec3::UnitX());
  CHECK(R * Vec3::UnitZ() == -Vec3::UnitY());
}

TEST_CASE("a LaserScan beam at α is our beam at φ = −α, and back", "[conventions][property]") {
  rc::prop("angles over the scanner's field of view", [] {
    const double alpha = *test::uniform(-2.4, 2.4), range = *test::uniform(0.1, 30.0);
    const Vec3 ros_point = range * Vec3(std::cos(alpha), std::sin(alpha), 0.0);  // LaserScan: α about z from x
    const Vec3 ours = point_l_line_scanner(range, -alpha);
    RC_ASSERT((rotation_l_from_ros_laser() * ros_point - ours).norm() < 1e-12 * range);
    RC_ASSERT((rotation_l_from_ros_laser().transpose() * ours - ros_point).norm() < 1e-12 * range);
  });
}

// ROS's body and world frames (REP-103) against b and o, for the navigation of a bag (docs/rosbag.md).

TEST_CASE("ENU is o with north and east swapped and down turned up, base_link is b with right and down turned", "[conventions][analytic]") {
  const Mat3 R = rotation_enu_from_ned();
  CHECK_NOTHROW(require_rotation(R, "R_enu_from_ned"));
  CHECK(R * Vec3::UnitX() == Vec3::UnitY());   // north is ENU's y
  CHECK(R * Vec3::UnitY() == Vec3::UnitX());   // east is ENU's x
  CHECK(R * Vec3::UnitZ() == -Vec3::UnitZ());  // down is −up
  CHECK(R * R == Mat3::Identity());
  const Mat3 B = rotation_b_from_ros_body();
  CHECK_NOTHROW(require_rotation(B, "R_b_from_flu"));
  CHECK(B * Vec3::UnitY() == -Vec3::UnitY());  // left is −right
  CHECK(B * Vec3::UnitZ() == -Vec3::UnitZ());  // up is −down
}

TEST_CASE("a level carrier heading north is base_link turned +90° about ENU's up, at rest it feels +g upwards", "[conventions][analytic]") {
  NavigationSolution north;  // Φ = Θ = Ψ = 0, at rest
  const RosNavigationState ros = ros_navigation_from_solution(north);
  // Forward (north) is ENU's y: a quarter turn counter-clockwise about up, q = (cos 45°, 0, 0, sin 45°).
  CHECK(ros.orientation.w() == Approx(std::sqrt(0.5)).epsilon(1e-15));
  CHECK(ros.orientation.z() == Approx(std::sqrt(0.5)).epsilon(1e-15));
  CHECK(std::abs(ros.orientation.x()) + std::abs(ros.orientation.y()) < 1e-15);
  // REP-145: an accelerometer at rest reads the ground's push, +g along base_link's up.
  CHECK((ros.linear_acceleration_m_s2 - Vec3(0.0, 0.0, kStandardGravity_m_s2)).norm() < 1e-14);

  NavigationSolution turning_right;  // heading east, Ψ̇ > 0 (clockwise seen from above), climbing 1 m/s
  turning_right.euler.psi_rad = std::numbers::pi / 2;
  turning_right.euler_rates.psi_rad_s = 0.2;
  turning_right.v_o_b_m_s = Vec3(0.0, 5.0, -1.0);
  const RosNavigationState east = ros_navigation_from_solution(turning_right);
  CHECK(east.orientation.angularDistance(Eigen::Quaterniond::Identity()) < 1e-15);  // base_link along ENU
  CHECK((east.angular_velocity_rad_s - Vec3(0.0, 0.0, -0.2)).norm() < 1e-15);       // clockwise about up
  CHECK((east.velocity_enu_m_s - Vec3(5.0, 0.0, 1.0)).norm() < 1e-15);
}

TEST_CASE("a navigation solution through ROS's messages and back is itself", "[conventions][property]") {
  rc::prop("attitudes away from gimbal lock, any rates, velocities and accelerations", [] {
    NavigationSolution s;
    s.euler = EulerAngles{*test::uniform(-3.1, 3.1), *test::uniform(-1.5, 1.5), *test::uniform(-3.1, 3.1)};
    const Vec3 rates = *test::vec3_in(-2.0, 2.0);
    s.euler_rates = EulerRates{rates.x(), rates.y(), rates.z()};
    s.v_o_b_m_s = *test::vec3_in(-30.0, 30.0);
    s.a_o_b_m_s2 = *test::vec3_in(-20.0, 20.0);
    const RosNavigationState ros = ros_navigation_from_solution(s);
    RC_ASSERT(std::abs(ros.orientation.norm() - 1.0) < 1e-15);
    const NavigationSolution back = solution_from_ros_navigation(ros, 1.5, Vec3(1.0, 2.0, 3.0));
    RC_ASSERT(back.t_nav_s == 1.5);
    RC_ASSERT(back.t_o_b_m == Vec3(1.0, 2.0, 3.0));
    RC_ASSERT((rotation_b_from_s(back.euler) - rotation_b_from_s(s.euler)).norm() < 1e-14);
    RC_ASSERT(std::abs(back.euler.theta_rad - s.euler.theta_rad) < 1e-12);
    RC_ASSERT(std::abs(back.euler_rates.phi_rad_s - s.euler_rates.phi_rad_s) < 1e-11);
    RC_ASSERT(std::abs(back.euler_rates.theta_rad_s - s.euler_rates.theta_rad_s) < 1e-11);
    RC_ASSERT(std::abs(back.euler_rates.psi_rad_s - s.euler_rates.psi_rad_s) < 1e-11);
    RC_ASSERT((back.v_o_b_m_s - s.v_o_b_m_s).norm() < 1e-13);
    RC_ASSERT((back.a_o_b_m_s2 - s.a_o_b_m_s2).norm() < 1e-13);
  });
}

TEST_CASE("body rates of Euler-angle rates invert ALG-attitude-body-rates' Euler-angle rates", "[ALG-attitude-body-rates][property]") {
  rc::prop("attitudes away from gimbal lock", [] {
    const EulerAngles e{*test::uniform(-3.1, 3.1), *test::uniform(-1.5, 1.5), *test::uniform(-3.1, 3.1)};
    const Vec3 omega = *test::vec3_in(-3.0, 3.0);
    const Vec3 back = body_rates_from_euler_rates(e, euler_rates_from_body_rates(e, omega));
    RC_ASSERT((back - omega).norm() < 1e-11 * (1.0 + omega.norm()) / std::cos(e.theta_rad));
  });
}

TEST_CASE("body rates of Euler-angle rates, by hand", "[ALG-attitude-body-rates][analytic]") {
  // Rolled by 90°, a pure yaw rate Ψ̇ turns about b's y axis (the wing now points down): q = Ψ̇.
  const Vec3 omega = body_rates_from_euler_rates(EulerAngles{std::numbers::pi / 2, 0.0, 0.0}, EulerRates{0.0, 0.0, 0.3});
  CHECK((omega - Vec3(0.0, 0.3, 0.0)).norm() < 1e-15);
  // Pitched up by 90°, yaw and roll rates are one motion: p = Φ̇ − Ψ̇.
  const Vec3 up = body_rates_from_euler_rates(EulerAngles{0.0, std::numbers::pi / 2, 0.0}, EulerRates{0.5, 0.0, 0.2});
  CHECK((up - Vec3(0.3, 0.0, 0.0)).norm() < 1e-15);
  CHECK(test::rejected_argument([] { body_rates_from_euler_rates({}, EulerRates{0.0, NAN, 0.0}); }) == "theta_rate_rad_s");
}

TEST_CASE("an orientation that is not a unit quaternion is rejected by name", "[conventions][analytic]") {
  RosNavigationState ros;
  ros.orientation = Eigen::Quaterniond(0.5, 0.0, 0.0, 0.0);
  CHECK(test::rejected_argument([&] { solution_from_ros_navigation(ros, 0.0, Vec3::Zero()); }) == "orientation");
  ros.orientation = Eigen::Quaterniond(NAN, 0.0, 0.0, 0.0);
  CHECK(test::rejected_argument([&] { solution_from_ros_navigation(ros, 0.0, Vec3::Zero()); }) == "orientation");
  ros.orientation = Eigen::Quaterniond(std::sqrt(0.5), 0.0, std::sqrt(0.5), 0.0);  // pitched straight up
  CHECK(test::rejected_argument([&] { solution_from_ros_navigation(ros, 0.0, Vec3::Zero()); }) == "theta_rad");
}
