// Which corner is the apex and which leg holds E (ALG-leg-pairing): by hand, on permuted exact views,
// and in the calibration that re-pairs at every solution.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <array>
#include <catch2/catch.hpp>

#include "fovx/calibration/leg_pairing.hpp"
#include "support/calibration_views.hpp"
#include "support/rejection.hpp"
#include "support/tolerances.hpp"

using namespace fovx;

namespace {

// The hand example's camera: f = 100 px, principal point (200, 150), camera = laser frame.
Mat3 hand_camera() {
  Mat3 K;
  K << 100, 0, 200, 0, 100, 150, 0, 0, 1;
  return K;
}

// Corners i0, i1, i2 of v's (a, b, c) as the new (a, b, c).
CalibrationView permuted(const CalibrationView& v, const std::array<int, 3>& order) {
  const std::array<Vec2, 3> c{v.a_px, v.b_px, v.c_px};
  CalibrationView out = v;
  out.a_px = c[static_cast<std::size_t>(order[0])];
  out.b_px = c[static_cast<std::size_t>(order[1])];
  out.c_px = c[static_cast<std::size_t>(order[2])];
  return out;
}

const std::array<std::array<int, 3>, 6> kOrders{{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};

bool same_corners(const CalibrationView& x, const CalibrationView& y) {
  return (x.a_px - y.a_px).norm() < 1e-9 && (x.b_px - y.b_px).norm() < 1e-9 && (x.c_px - y.c_px).norm() < 1e-9;
}

Mat4 nominal_mounting() { return homogeneous_transform(Mat3::Identity(), Vec3(0.0, 0.07, 0.0)); }

}  // namespace

TEST_CASE("a view given base-first is paired back by hand", "[ALG-leg-pairing][analytic]") {
  // Apex (200, 50), base (100, 250)–(300, 250); the scan row v = 150 crosses the legs at (150, 150) and
  // (250, 150), i.e. E = (−1, 0, 2), F = (1, 0, 2) at depth 2. Given as a = left base, b = right base,
  // c = apex, the apex is given corner 2 and E's leg ends at given corner 0.
  const CalibrationView given{Vec2(100, 250), Vec2(300, 250), Vec2(200, 50), Vec3(-1, 0, 2), Vec3(1, 0, 2)};
  const auto p = paired_legs(given, hand_camera(), Mat4::Identity());
  REQUIRE(p);
  CHECK(p->apex == 2);
  CHECK(p->e_leg_end == 0);
  CHECK(p->relabelled());
  CHECK(p->view.a_px == Vec2(200, 50));
  CHECK(p->view.b_px == Vec2(100, 250));
  CHECK(p->rms_px == Approx(0.0).margin(1e-9));
  // Every corner lies 100 px from the row v = 150; the legs cross it at e and f exactly (parameters 0
  // and 1 along e→f), the other way round 1 + 1 parameters off, i.e. half of 2 × |ef| = 100 px.
  CHECK(p->apex_margin_px == fovx::test::near_exact(100.0));
  CHECK(p->leg_margin_px == fovx::test::near_exact(100.0));
  // e→f is horizontal, both legs rise at atan(200/100) = 63.43°.
  CHECK(p->crossing_angle_deg == fovx::test::near_exact(std::atan(2.0) * 180.0 / M_PI));
  LegPairingOptions o;
  CHECK(pairing_is_unambiguous(*p, o));
  const CalibrationView behind{given.a_px, given.b_px, given.c_px, Vec3(-1, 0, -2), Vec3(1, 0, 2)};
  CHECK_FALSE(paired_legs(behind, hand_camera(), Mat4::Identity()));
}

TEST_CASE("a non-finite corner, point or mounting is rejected under its own name", "[ALG-leg-pairing][analytic]") {
  const CalibrationView given{Vec2(100, 250), Vec2(300, 250), Vec2(200, 50), Vec3(-1, 0, 2), Vec3(1, 0, 2)};
  const auto rejected_for = [&](CalibrationView view, const Mat4& T_c_from_l) {
    return test::rejected_argument([&] { paired_legs(view, hand_camera(), T_c_from_l); });
  };
  // The view's own names, not the distance's point e for the corners or the transform's p_b for the laser points.
  CalibrationView spoiled = given;
  spoiled.a_px.x() = NAN;
  CHECK(rejected_for(spoiled, Mat4::Identity()) == "view.a_px");
  spoiled = given;
  spoiled.c_px.y() = INFINITY;
  CHECK(rejected_for(spoiled, Mat4::Identity()) == "view.c_px");
  spoiled = given;
  spoiled.E_l_m.z() = NAN;
  CHECK(rejected_for(spoiled, Mat4::Identity()) == "view.E_l_m");
  Mat4 T = Mat4::Identity();
  T(0, 3) = NAN;
  CHECK(rejected_for(given, T) == "T_c_from_l");
}

TEST_CASE("a pairing counts only when both margins reach the minimum", "[ALG-leg-pairing][analytic]") {
  const LegPairingOptions o;  // 8 px
  LegPairing p;
  p.apex_margin_px = 7.9;
  p.leg_margin_px = 50.0;
  CHECK_FALSE(pairing_is_unambiguous(p, o));
  p.apex_margin_px = 8.0;
  CHECK(pairing_is_unambiguous(p, o));
  p.leg_margin_px = 7.9;
  CHECK_FALSE(pairing_is_unambiguous(p, o));
  // A scan line that misses the triangle (all corners below v = 150 in the hand camera) pairs nothing.
  const CalibrationView missed{Vec2(200, 160), Vec2(100, 250), Vec2(300, 250), Vec3(-1, 0, 2), Vec3(1, 0, 2)};
  CHECK_FALSE(paired_legs(missed, hand_camera(), Mat4::Identity()));
}

TEST_CASE("any order of an exact view's corners is paired back at the true mounting", "[ALG-leg-pairing][property]") {
  rc::prop("random target pose, one of the six orders", [] {
    Rng rng(*rc::gen::inRange(0u, 100000u));
    const Mat3 K = test::vga_camera_matrix();
    const Mat4 truth = test::bracket_mounting();
    const CalibrationView view = test::random_views(K, truth, 1, rng).front();
    const auto& order = kOrders[static_cast<std::size_t>(*rc::gen::inRange(0, 6))];
    const auto p = paired_legs(permuted(view, order), K, truth);
    RC_ASSERT(p.has_value());
    RC_ASSERT(same_corners(p->view, view));
    RC_ASSERT(p->rms_px < 1e-6);
    RC_ASSERT(p->relabelled() == (order != kOrders[0]));
  });
}

TEST_CASE("swapped legs and wrong apexes are detected and the mounting recovered", "[ALG-leg-pairing][ERR-3.6][property]") {
  rc::prop("12 exact views in random corner orders, solved from the nominal mounting", [] {
    Rng rng(*rc::gen::inRange(0u, 100000u));
    const Mat3 K = test::vga_camera_matrix();
    const Mat4 truth = test::bracket_mounting();
    const auto views = test::random_views(K, truth, 12, rng);
    std::vector<CalibrationView> given;
    std::vector<bool> reordered;
    for (const auto& v : views) {
      const std::size_t k = static_cast<std::size_t>(*rc::gen::inRange(0, 6));
      given.push_back(permuted(v, kOrders[k]));
      reordered.push_back(k != 0);
    }
    const PairedCalibration c = solve_with_paired_legs(given, K, nominal_mounting());
    RC_ASSERT(c.result.has_value());
    RC_ASSERT(c.pairing_stable);
    RC_ASSERT((c.result->T_c_from_l - truth).cwiseAbs().maxCoeff() < 1e-6);
    for (std::size_t i = 0; i < views.size(); ++i) {
      // A view is left out only when even the truth cannot tell its legs apart (a small, far target).
      RC_ASSERT(c.views[i].used || !pairing_is_unambiguous(*paired_legs(views[i], K, truth), LegPairingOptions{}));
      RC_ASSERT(same_corners(c.views[i].pairing->view, views[i]));
      RC_ASSERT(c.views[i].pairing->relabelled() == reordered[i]);
    }
  });
}

TEST_CASE("a view whose legs the scan meets at a grazing angle is skipped as degenerate", "[ALG-leg-pairing][analytic]") {
  Rng rng(11);
  const Mat3 K = test::vga_camera_matrix();
  auto views = test::random_views(K, Mat4::Identity(), 8, rng);
  // E = (−1, 0, 2), F = (1, 0, 2) project to (29.5, 239.5) and (609.5, 239.5). Apex (319.5, 209.5), base
  // corners (−260.5, 269.5) and (899.5, 269.5): the legs pass through e and f, rising 30 px over 290 px,
  // so the scan meets them at atan(30/290) = 5.91°.
  views.push_back(CalibrationView{Vec2(319.5, 209.5), Vec2(-260.5, 269.5), Vec2(899.5, 269.5), Vec3(-1, 0, 2), Vec3(1, 0, 2)});
  const PairedCalibration c = solve_with_paired_legs(views, K, Mat4::Identity());
  REQUIRE(c.result);
  const PairedViewOutcome& grazing = c.views.back();
  REQUIRE(grazing.pairing);
  CHECK(grazing.pairing->crossing_angle_deg == fovx::test::near_exact(std::atan(30.0 / 290.0) * 180.0 / M_PI));
  CHECK_FALSE(grazing.used);
  CHECK(grazing.why_not.find("degenerate view") != std::string::npos);
  for (std::size_t i = 0; i + 1 < c.views.size(); ++i) CHECK(c.views[i].used);
}

TEST_CASE("fewer than six usable views: no result, and the reason", "[ALG-leg-pairing][analytic]") {
  Rng rng(12);
  const Mat3 K = test::vga_camera_matrix();
  const auto views = test::random_views(K, test::bracket_mounting(), 5, rng);
  const PairedCalibration c = solve_with_paired_legs(views, K, test::bracket_mounting());
  CHECK_FALSE(c.result);
  CHECK(c.why_not.find("only 5 views") != std::string::npos);
}

TEST_CASE("a laser point that overflows with the camera and the mounting is named as the view's point", "[ALG-leg-pairing][bad-input]") {
  // E = 1e308 is the view's point, not the distance helper's parameter a: K·p_c overflows to inf.
  CalibrationView view{Vec2(100, 250), Vec2(300, 250), Vec2(200, 50), Vec3(1e308, 0, 2), Vec3(1, 0, 2)};
  CHECK(test::rejected_argument([&] { paired_legs(view, hand_camera(), Mat4::Identity()); }) == "view.E_l_m");
  view.E_l_m = Vec3(-1, 0, 2);
  view.F_l_m = Vec3(0, -1e308, 2);
  CHECK(test::rejected_argument([&] { paired_legs(view, hand_camera(), Mat4::Identity()); }) == "view.F_l_m");
  // Behind the camera a point has no image however far it lies: no pairing, no overflow.
  view.F_l_m = Vec3(1e308, 0, -2);
  CHECK_FALSE(paired_legs(view, hand_camera(), Mat4::Identity()));
}
