// Our l against a ROS laser frame (spec/conventions.md, "ROS frames (REP-103)").
#include <catch2/catch.hpp>
#include <rapidcheck.h>
#include <rapidcheck/catch.h>

#include <cmath>

#include "core/require.hpp"
#include "geometry/ros_frames.hpp"
#include "sensors/scan_geometry.hpp"
#include "support/geometry_generators.hpp"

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
