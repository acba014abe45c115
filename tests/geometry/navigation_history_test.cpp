// spec: ALG-sensor-pose-at-time
// The pose of a mounted sensor at any time: the solution chosen for it (valid, or published) and EQ-2.13.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>

#include "fovx/geometry/navigation_history.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;
using fovx::test::max_abs_difference;
using fovx::test::moving_north_at;

namespace {

// A camera 1 m below the carrier, looking forward: c's z along b's x.
Transform<frame::b, frame::c> camera_below() {
  Mat3 R_b_from_c;
  R_b_from_c << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  return Transform<frame::b, frame::c>::from_rotation_translation(R_b_from_c, Vec3(0, 0, 1), "T_b_from_c");
}

}  // namespace

TEST_CASE("the sensor's pose from the solution valid last, or published last, by hand", "[ALG-sensor-pose-at-time][analytic]") {
  // Valid at 0 s (published at 0.05 s) moving north at 1 m/s; valid at 1 s at 5 m, standing, published at 1.3 s.
  const NavigationHistory navigation({moving_north_at(0.0, 0.0, 1.0), moving_north_at(1.0, 5.0, 0.0)}, {0.05, 1.3});
  const Transform<frame::o, frame::c> at_half = transform_o_from_sensor_at(navigation, camera_below(), 0.5);
  CHECK(max_abs_difference(at_half.translation(), Vec3(0.5, 0, 1)) == 0.0);
  CHECK(max_abs_difference(at_half * Vec3(0, 0, 2), Vec3(2.5, 0, 1)) == 0.0);  // 2 m ahead of the camera
  // At 1.1 s the solution of 1 s is valid, but an onboard computer only has the one of 0 s: 1.1 m north.
  CHECK(transform_o_from_sensor_at(navigation, camera_below(), 1.1).translation().x() == 5.0);
  CHECK(transform_o_from_sensor_at(navigation, camera_below(), 1.1, NavigationChoice::published_by).translation().x() ==
        Approx(1.1).epsilon(1e-15));
  CHECK(navigation.solution_for(1.3, NavigationChoice::published_by)->t_nav_s == 1.0);
  CHECK(navigation.solution_for(0.01, NavigationChoice::published_by) == nullptr);
  CHECK(navigation.solution_for(-0.01) == nullptr);
  // NaN would fall through every comparison to the last solution, −∞ before all: neither is a time.
  CHECK(fovx::test::rejected_argument([&] { navigation.solution_for(NAN); }) == "t_s");
  CHECK(fovx::test::rejected_argument([&] { navigation.solution_for(-INFINITY, NavigationChoice::published_by); }) == "t_s");
}

TEST_CASE("bad navigation histories and times are rejected by name", "[ALG-sensor-pose-at-time][analytic]") {
  using fovx::test::rejected_argument;
  CHECK(rejected_argument([] { NavigationHistory({}); }) == "navigation");
  CHECK(rejected_argument([] { NavigationHistory({moving_north_at(1, 0, 0), moving_north_at(1, 0, 0)}); }) == "navigation[1].t_nav_s");
  CHECK(rejected_argument([] { NavigationHistory({moving_north_at(1, 0, 0)}, {0.5}); }) == "navigation[0].t_publish_s");
  CHECK(rejected_argument([] { NavigationHistory({moving_north_at(1, 0, 0)}, {1.0, 2.0}); }) == "navigation");
  // Every field EQ-2.13 extrapolates from must be finite, in every solution, used or not.
  const auto spoiled = [](auto spoil) {
    NavigationSolution second = moving_north_at(2, 0, 0);
    spoil(second);
    return rejected_argument([&] { NavigationHistory({moving_north_at(1, 0, 0), second}); });
  };
  CHECK(spoiled([](NavigationSolution& n) { n.t_o_b_m.y() = NAN; }) == "navigation[1].t_o_b_m");
  CHECK(spoiled([](NavigationSolution& n) { n.v_o_b_m_s.z() = INFINITY; }) == "navigation[1].v_o_b_m_s");
  CHECK(spoiled([](NavigationSolution& n) { n.a_o_b_m_s2.x() = NAN; }) == "navigation[1].a_o_b_m_s2");
  CHECK(spoiled([](NavigationSolution& n) { n.euler.theta_rad = NAN; }) == "navigation[1].theta_rad");
  CHECK(spoiled([](NavigationSolution& n) { n.euler_rates.psi_rad_s = -INFINITY; }) == "navigation[1].psi_rate_rad_s");
  const NavigationHistory navigation({moving_north_at(1.0, 0, 0)}, {1.5});
  CHECK(rejected_argument([&] { navigation.transform_o_from_b_at(0.5); }) == "t_s");
  CHECK(rejected_argument([&] { navigation.transform_o_from_b_at(1.2, NavigationChoice::published_by); }) == "t_s");
  CHECK(rejected_argument([&] { navigation.transform_o_from_b_at(NAN); }) == "t_s");
}

TEST_CASE("the pose at a time is EQ-2.13 of the chosen solution composed with the mounting", "[ALG-sensor-pose-at-time][property]") {
  rc::prop("random histories with latencies", [] {
    const fovx::test::ConstantRateMotion motion{
        *fovx::test::vec3_in(-50, 50),
        *fovx::test::vec3_in(-15, 15),
        *fovx::test::vec3_in(-3, 3),
        {*fovx::test::uniform(-0.2, 0.2), *fovx::test::uniform(-0.2, 0.2), *fovx::test::uniform(-3, 3)},
        {*fovx::test::uniform(-1, 1), *fovx::test::uniform(-1, 1), *fovx::test::uniform(-1, 1)}};
    std::vector<NavigationSolution> solutions;
    std::vector<double> published;
    for (int k = 0; k < 6; ++k) {
      solutions.push_back(motion.at(0.02 * k));
      published.push_back(0.02 * k + *fovx::test::uniform(0.0, 0.05));
    }
    const NavigationHistory navigation(solutions, published);
    const Mat4 T_b_from_s = *fovx::test::any_rigid_transform();
    const auto mounting = Transform<frame::b, frame::l>::from_matrix(T_b_from_s, "T_b_from_s");
    const double t = *fovx::test::uniform(0.05, 0.2);
    for (const NavigationChoice choice : {NavigationChoice::valid_at, NavigationChoice::published_by}) {
      const NavigationSolution* chosen = navigation.solution_for(t, choice);
      RC_ASSERT(chosen != nullptr);
      RC_ASSERT(chosen->t_nav_s <= t);
      const std::size_t k = static_cast<std::size_t>(chosen - navigation.solutions().data());
      if (choice == NavigationChoice::published_by) RC_ASSERT(published[k] <= t);
      // No later solution qualifies.
      for (std::size_t j = k + 1; j < solutions.size(); ++j) {
        RC_ASSERT(solutions[j].t_nav_s > t || (choice == NavigationChoice::published_by && published[j] > t));
      }
      const Mat4 expected = compose(transform_o_from_b(pose_extrapolated(*chosen, t)), T_b_from_s);
      RC_ASSERT(max_abs_difference(transform_o_from_sensor_at(navigation, mounting, t, choice).matrix(), expected) == 0.0);
    }
    // Eq. 2.13 is exact for this motion: the valid-at pose is the true pose.
    const NavigationSolution truth = motion.at(t);
    RC_ASSERT(max_abs_difference(navigation.transform_o_from_b_at(t).translation(), truth.t_o_b_m) < 1e-9);
  });
}

TEST_CASE("a time before the first solution is named with the solution's time it lies before", "[ALG-sensor-pose-at-time][bad-input]") {
  // The bound is the navigation's: a t_nav_s put too late is found by its name in the message.
  const NavigationHistory navigation({moving_north_at(1.0, 0, 0)});
  CHECK_THAT(fovx::test::rejection_message([&] { navigation.transform_o_from_b_at(0.5); }),
             Catch::StartsWith("argument 't_s'") && Catch::Contains("t_nav_s is 1)"));
}
