// spec: EQ-2.20
#include <rapidcheck/catch.h>
#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/geometry/motion_compensation.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;
using fovx::test::max_abs_difference;
using fovx::test::moving_north_at;

namespace {

std::string rejected_argument(const std::vector<TimedLaserPoint>& points, const LaserPlatform& platform) {
  return fovx::test::rejected_argument([&] { points_o_motion_compensated(points, platform); });
}

}  // namespace

TEST_CASE("a scanner approaching a wall at 1 m/s, by hand", "[EQ-2.20][analytic]") {
  LaserPlatform platform;
  platform.navigation = {moving_north_at(0.0, 0.0, 1.0)};
  // The wall is at north = 5 m: seen at 5, 4 and 3 m at t = 0, 1, 2 s.
  const std::vector<TimedLaserPoint> points{{0.0, Vec3(5, 0, 0)}, {1.0, Vec3(4, 0, 0)}, {2.0, Vec3(3, 1, 0)}};
  const auto compensated = points_o_motion_compensated(points, platform);
  CHECK(max_abs_difference(compensated[0], Vec3(5, 0, 0)) == 0.0);
  CHECK(max_abs_difference(compensated[1], Vec3(5, 0, 0)) == 0.0);
  CHECK(max_abs_difference(compensated[2], Vec3(5, 1, 0)) == 0.0);
  // Fig. 2.6's uncompensated cloud: every point with the pose at t = 2 s (2 m further north).
  const auto single = points_o_single_pose(points, platform, 2.0);
  CHECK(max_abs_difference(single[0], Vec3(7, 0, 0)) == 0.0);
  CHECK(max_abs_difference(single[2], Vec3(5, 1, 0)) == 0.0);
}

TEST_CASE("each point uses the latest navigation solution valid at its time", "[EQ-2.20][analytic]") {
  LaserPlatform platform;
  platform.navigation = {moving_north_at(0.0, 0.0, 0.0), moving_north_at(1.0, 10.0, 0.0)};
  const std::vector<TimedLaserPoint> points{{0.5, Vec3::Zero()}, {1.0, Vec3::Zero()}, {1.5, Vec3::Zero()}};
  const auto p = points_o_motion_compensated(points, platform);
  CHECK(p[0].x() == 0.0);
  CHECK(p[1].x() == 10.0);
  CHECK(p[2].x() == 10.0);
}

TEST_CASE("bad navigation histories and points are rejected by name", "[EQ-2.20][analytic]") {
  LaserPlatform platform;
  const std::vector<TimedLaserPoint> points{{0.5, Vec3::Zero()}};
  CHECK(rejected_argument(points, platform) == "navigation");
  platform.navigation = {moving_north_at(1.0, 0, 0), moving_north_at(1.0, 0, 0)};
  CHECK(rejected_argument(points, platform) == "navigation[1].t_nav_s");
  platform.navigation = {moving_north_at(1.0, 0, 0)};
  CHECK(rejected_argument(points, platform) == "points[0].t_s");
  CHECK(rejected_argument({{2.0, Vec3(NAN, 0, 0)}}, platform) == "points[0].p_l_m");
}

TEST_CASE("motion compensation of a moving scanner's scan of a static wall reproduces the wall", "[EQ-2.20][property]") {
  rc::prop("every compensated point lies on the wall plane", [] {
    const fovx::test::ConstantRateMotion motion{
        *fovx::test::vec3_in(-5, 5),
        *fovx::test::vec3_in(-15, 15),
        *fovx::test::vec3_in(-3, 3),
        {*fovx::test::uniform(-0.2, 0.2), *fovx::test::uniform(-0.2, 0.2), *fovx::test::uniform(-3, 3)},
        {*fovx::test::uniform(-1, 1), *fovx::test::uniform(-1, 1), *fovx::test::uniform(-1, 1)}};
    LaserPlatform platform;
    platform.T_b_from_l = homogeneous_transform(*fovx::test::any_rotation(), *fovx::test::vec3_in(-0.5, 0.5));
    for (int k = 0; k < 4; ++k) platform.navigation.push_back(motion.at(0.01 * k));
    // A wall: unit normal n, offset d (n·p = d), far enough that the scanner stays on one side.
    const Vec3 n = (*fovx::test::vec3_in(-1, 1) + Vec3(0, 0, 1e-3)).normalized();
    const double d = 40.0 + n.dot(motion.p0);
    std::vector<TimedLaserPoint> points;
    for (int i = 0; i < 200; ++i) {
      const double t = 0.001 + 0.03 * i / 200.0;
      const NavigationSolution pose = motion.at(t);
      // The truth is built with Eigen's AngleAxis (z-y'-x'': R_o_from_b = Rz(ψ)·Ry(θ)·Rx(φ)) and a plain
      // product, not with the frame functions that motion compensation itself calls.
      Mat4 T_o_from_b = Mat4::Identity();
      T_o_from_b.topLeftCorner<3, 3>() =
          (Eigen::AngleAxisd(pose.euler.psi_rad, Vec3::UnitZ()) * Eigen::AngleAxisd(pose.euler.theta_rad, Vec3::UnitY()) *
           Eigen::AngleAxisd(pose.euler.phi_rad, Vec3::UnitX()))
              .toRotationMatrix();
      T_o_from_b.topRightCorner<3, 1>() = pose.t_o_b_m;
      const Mat4 T_o_from_l = T_o_from_b * platform.T_b_from_l;
      const double phi = -2.3 + 4.6 * i / 200.0;
      const Vec3 direction_l(std::sin(phi), 0.0, std::cos(phi));
      const Vec3 origin_o = T_o_from_l.topRightCorner<3, 1>();
      const double along = n.dot(T_o_from_l.topLeftCorner<3, 3>() * direction_l);
      if (along < 0.05) continue;
      points.push_back({t, (d - n.dot(origin_o)) / along * direction_l});
    }
    RC_PRE(!points.empty());
    for (const Vec3& p : points_o_motion_compensated(points, platform)) RC_ASSERT(std::abs(n.dot(p) - d) < 1e-8);
  });
}
