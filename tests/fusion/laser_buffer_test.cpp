// spec: ALG-laser-buffer, EQ-4.1, EQ-4.2
// The laser buffer of §4.3.2: beams in o at their own time, the last n_buf complete scans at an exposure,
// projected into the edge image with the pose at the exposure time.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/fusion/laser_buffer.hpp"
#include "fovx/geometry/motion_compensation.hpp"
#include "support/cameras.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;
using fovx::test::max_abs_difference;

namespace {

std::vector<ScanRays> scans_ending_at(const std::vector<double>& t_end_s) {
  std::vector<ScanRays> scans;
  for (std::size_t k = 0; k < t_end_s.size(); ++k) scans.push_back(ScanRays{static_cast<int>(k), {}, t_end_s[k]});
  return scans;
}

Camera ideal_camera() { return test::pinhole_camera(320, 240, 290.0); }

NavigationHistory standing_still(const NavigationSolution& at) { return NavigationHistory({at}); }

}  // namespace

TEST_CASE("the buffer holds the last n_buf scans complete by the exposure, by hand", "[ALG-laser-buffer][analytic]") {
  const std::vector<ScanRays> scans = scans_ending_at({0.025, 0.05, 0.075, 0.1, 0.125});
  const auto at = [&](double t_c, int n) {
    std::vector<int> indices;
    for (const ScanRays* s : buffered_scans_at(scans, t_c, LaserBufferParameters{n})) indices.push_back(s->scan);
    return indices;
  };
  CHECK(at(0.11, 9) == std::vector<int>{0, 1, 2, 3});
  CHECK(at(0.11, 2) == std::vector<int>{2, 3});
  CHECK(at(0.1, 2) == std::vector<int>{2, 3});  // a scan ending at t_c is complete
  CHECK(at(0.099, 1) == std::vector<int>{2});   // the scan in progress is not used
  CHECK(at(0.02, 9).empty());
  CHECK_THROWS_AS(at(0.1, 0), InvalidArgument);
  CHECK(fovx::test::rejected_argument([] { buffered_scans_at(scans_ending_at({0.05, 0.07, 0.025}), 1.0, {}); }) == "scans[2].t_end_s");
  CHECK_THROWS_WITH(buffered_scans_at(scans, NAN, {}), Catch::Contains("t_c_s"));
  CHECK(fovx::test::rejected_argument([] { buffered_scans_at(scans_ending_at({0.025, NAN}), 1.0, {}); }) == "scans[1].t_end_s");
}

TEST_CASE("every buffered scan was complete before the exposure, and the tail is the newest", "[ALG-laser-buffer][property]") {
  rc::prop("random scan ends and exposures", [] {
    const int count = *rc::gen::inRange(0, 30);
    std::vector<double> ends;
    double t = 0.0;
    for (int k = 0; k < count; ++k) ends.push_back(t += *test::uniform(0.0, 0.05));
    const std::vector<ScanRays> scans = scans_ending_at(ends);
    const double t_c = *test::uniform(-0.1, 1.6);
    const int n = *rc::gen::inRange(1, 12);
    const auto buffer = buffered_scans_at(scans, t_c, LaserBufferParameters{n});
    const auto complete = static_cast<int>(std::count_if(ends.begin(), ends.end(), [&](double e) { return e <= t_c; }));
    RC_ASSERT(static_cast<int>(buffer.size()) == std::min(n, complete));
    for (const ScanRays* s : buffer) RC_ASSERT(s->t_end_s <= t_c);
    if (!buffer.empty()) RC_ASSERT(buffer.back()->scan == complete - 1);
  });
}

TEST_CASE("a beam into o at its time: the mounting and the pose applied, by hand", "[EQ-4.1][analytic]") {
  // Carrier at (10, 0, -5) heading east (ψ = 90°); laser 1 m ahead of b, axes of b.
  NavigationSolution nav;
  nav.t_o_b_m = Vec3(10, 0, -5);
  nav.euler.psi_rad = test::kPi / 2;
  const NavigationHistory history = standing_still(nav);
  const auto T_b_from_l = Transform<frame::b, frame::l>::from_rotation_translation(Mat3::Identity(), Vec3(1, 0, 0), "T_b_from_l");
  const std::vector<Vec3> p_o = points_o_motion_compensated({{0.5, Vec3(2, 0, 0)}}, history, T_b_from_l);
  // p_b = (3, 0, 0): 3 m ahead, which is east.
  CHECK(max_abs_difference(p_o.front(), Vec3(10, 3, -5)) < 1e-12);
}

TEST_CASE("a beam of a carrier standing still lands at one place whenever it is measured", "[EQ-4.1][property]") {
  rc::prop("random poses, mountings and times", [] {
    NavigationSolution nav;
    nav.t_o_b_m = *test::vec3_in(-50, 50);
    nav.euler = *test::any_euler();
    const NavigationHistory history = standing_still(nav);
    const auto T_b_from_l = Transform<frame::b, frame::l>::from_matrix(*test::any_rigid_transform(), "T_b_from_l");
    const Vec3 p_l = *test::vec3_in(-30, 30);
    const double t1 = *test::uniform(0, 10), t2 = *test::uniform(0, 10);
    const auto a = points_o_motion_compensated({{t1, p_l}}, history, T_b_from_l);
    const auto b = points_o_motion_compensated({{t2, p_l}}, history, T_b_from_l);
    RC_ASSERT(max_abs_difference(a.front(), b.front()) < 1e-9);
  });
}

// The carrier standing still above cannot tell a beam's own time from any other: a moving one can. At
// a constant velocity and a constant attitude, EQ-2.13's pose moves by v·Δt, so two beams of one scan
// with the same p_l land v·(t₂ − t₁) apart, whatever the mounting.
TEST_CASE("beams of a moving carrier land where the carrier was at each beam's own time", "[EQ-4.1][property]") {
  rc::prop("constant velocity, random attitude, mounting and beam times", [] {
    NavigationSolution nav;
    nav.t_o_b_m = *test::vec3_in(-50, 50);
    nav.v_o_b_m_s = *test::vec3_in(-20, 20);
    nav.euler = *test::any_euler();
    const NavigationHistory history({nav});
    const auto T_b_from_l = Transform<frame::b, frame::l>::from_matrix(*test::any_rigid_transform(), "T_b_from_l");
    const Vec3 p_l = *test::vec3_in(-30, 30);
    const double t1 = *test::uniform(0, 0.1), t2 = *test::uniform(0, 0.1);
    RC_CLASSIFY(std::abs(t2 - t1) * nav.v_o_b_m_s.norm() > 0.5, "beams more than 0.5 m apart");
    const auto p_o = points_o_motion_compensated({{t1, p_l}, {t2, p_l}}, history, T_b_from_l);
    RC_ASSERT(max_abs_difference(p_o[1] - p_o[0], nav.v_o_b_m_s * (t2 - t1)) < 1e-9);
  });
}

TEST_CASE("a point measured and seen at one pose lands on its own pixel: the chain's directions", "[EQ-4.2][ERR-4.3][ERR-4.15][analytic]") {
  // Camera = laser frame, 0.2 m ahead of b; carrier level at the origin. A laser point 10 m along the
  // viewing axis and 1 m to the right is seen at u = c_x + f·1/10, v = c_y.
  NavigationSolution nav;
  const NavigationHistory history = standing_still(nav);
  Mat3 R_b_from_c;  // the optical axis z_c forward (x_b), x_c right (y_b), y_c down (z_b)
  R_b_from_c << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  const auto T_b_from_c = Transform<frame::b, frame::c>::from_rotation_translation(R_b_from_c, Vec3(0.2, 0, 0), "T_b_from_c");
  const auto T_b_from_l = T_b_from_c * Transform<frame::c, frame::l>();
  const std::vector<Vec3> p_o = points_o_motion_compensated({{0.0, Vec3(1, 0, 10)}}, history, T_b_from_l);
  const auto T_c_from_o = transform_c_from_o_at(history, T_b_from_c, 0.0);
  CHECK(max_abs_difference(T_c_from_o * p_o.front(), Vec3(1, 0, 10)) < 1e-12);
  ScanRays scan{0, {LaserRay{Vec3::Zero(), p_o.front(), 0.0, std::sqrt(101.0), 7}}, 0.0};
  const ProjectedBuffer projected = projected_buffer({&scan}, T_c_from_o, ideal_camera());
  REQUIRE(projected.tail.size() == 1);
  CHECK(max_abs_difference(projected.tail.front().q_px, Vec2(159.5 + 29.0, 119.5)) < 1e-9);
  CHECK(projected.tail.front().beam == 7);
  CHECK_THROWS_WITH(transform_c_from_o_at(NavigationHistory({[] {
                                            NavigationSolution late;
                                            late.t_nav_s = 5.0;
                                            return late;
                                          }()}),
                                          T_b_from_c, 1.0),
                    Catch::Contains("t_c_s"));
}

TEST_CASE("projecting the buffer keeps every beam in the image and counts the others", "[EQ-4.2][property]") {
  rc::prop("random clouds in front of and behind the camera", [] {
    ScanRays tail{3, {}, 1.0}, older{2, {}, 0.9};
    for (ScanRays* s : {&older, &tail}) {
      const int n = *rc::gen::inRange(0, 40);
      for (int i = 0; i < n; ++i) s->rays.push_back(LaserRay{Vec3::Zero(), *test::vec3_in(-20, 20), 0.0, 1.0, i});
    }
    const auto T_c_from_o = Transform<frame::c, frame::o>::from_matrix(*test::any_rigid_transform(), "T_c_from_o");
    const Camera camera = ideal_camera();
    const ProjectedBuffer p = projected_buffer({&older, &tail}, T_c_from_o, camera);
    RC_ASSERT(p.buffer.size() + p.behind_camera + p.outside_image == older.rays.size() + tail.rays.size());
    for (const ProjectedBeam& b : p.buffer) {
      RC_ASSERT(b.p_c.z() > 0.0);
      RC_ASSERT(max_abs_difference(b.p_c, T_c_from_o * b.p_o) < 1e-12);
      const bool inside =
          b.q_px.x() >= -0.5 && b.q_px.x() < camera.width_px - 0.5 && b.q_px.y() >= -0.5 && b.q_px.y() < camera.height_px - 0.5;
      RC_ASSERT(inside);
    }
    for (const ProjectedBeam& b : p.tail) RC_ASSERT(b.scan == 3);
  });
}
