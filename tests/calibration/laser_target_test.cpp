// The target in one laser scan: the reflector peaks, the flanks, the regression line and E, F.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>

#include <numbers>
#include "fovx/calibration/laser_target.hpp"
#include "fovx/sensors/scan_geometry.hpp"
#include "fovx/sim/simulation.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;

namespace {

// Beams from −0.5 rad in steps of 0.005 rad over a flat target across the line z = depth + tilt·x
// for |x| ≤ half_width, a background at 5 m; intensity 500 on the target, 100 behind it, and the
// strips: the beams whose points come nearest to x = strip_left and x = strip_right read 12000.
struct SyntheticTarget {
  double depth_m = 2.0, tilt = 0.0, half_width_m = 0.5, strip_left_m = -0.2, strip_right_m = 0.25;
};

TargetScan synthetic_scan(const SyntheticTarget& t) {
  TargetScan scan;
  scan.first_beam_angle_rad = -0.5;
  scan.angular_step_rad = 0.005;
  int nearest_left = -1, nearest_right = -1;
  double best_left = 1e9, best_right = 1e9;
  for (int i = 0; i <= 200; ++i) {
    const double phi = scan.first_beam_angle_rad + i * scan.angular_step_rad;
    const double r = t.depth_m / (std::cos(phi) - t.tilt * std::sin(phi));  // z = r cos φ = depth + tilt·r sin φ
    const double x = r * std::sin(phi);
    const bool on = std::abs(x) <= t.half_width_m;
    scan.ranges_m.push_back(on ? r : 5.0 / std::cos(phi));
    scan.intensities.push_back(on ? 500.0 : 100.0);
    if (on && std::abs(x - t.strip_left_m) < best_left) best_left = std::abs(x - t.strip_left_m), nearest_left = i;
    if (on && std::abs(x - t.strip_right_m) < best_right) best_right = std::abs(x - t.strip_right_m), nearest_right = i;
  }
  scan.intensities[static_cast<std::size_t>(nearest_left)] = 12000.0;
  scan.intensities[static_cast<std::size_t>(nearest_right)] = 12000.0;
  return scan;
}

Vec3 beam_point(const TargetScan& s, int i) {
  return point_l_line_scanner(s.ranges_m[static_cast<std::size_t>(i)], s.first_beam_angle_rad + i * s.angular_step_rad);
}

}  // namespace

TEST_CASE("a flat target 2 m ahead: its peaks, flanks, line and E, F by hand", "[ALG-target-laser-features][analytic]") {
  const TargetScan scan = synthetic_scan({});
  std::string why;
  const auto f = laser_target_features(scan, TargetSearch{}, why);
  REQUIRE(f);
  // x = 2 tan φ: the strip at x = −0.2 is nearest to φ = atan(−0.1) = −0.0997 → beam 80 (φ = −0.1);
  // x = 0.25 → φ = 0.1244 → beam 125 (φ = 0.125). The target ends at |x| = 0.5, φ = ±0.24498: beam 51
  // (φ = −0.245) is just off it, so the flanks are beams 52 and 148.
  CHECK(f->r0 == 80);
  CHECK(f->r1 == 125);
  CHECK(f->d0 == 52);
  CHECK(f->d1 == 148);
  CHECK(f->E.isApprox(Vec3(2.0 * std::tan(-0.1), 0.0, 2.0), 1e-9));  // U0 lies on the line already
  CHECK(f->F.isApprox(Vec3(2.0 * std::tan(0.125), 0.0, 2.0), 1e-9));
  CHECK(f->line.n.isApprox(Vec3(1, 0, 0), 1e-9));
}

TEST_CASE("clutter and missing strips are told apart", "[ALG-target-laser-features][analytic]") {
  TargetScan scan = synthetic_scan({});
  scan.intensities[10] = 20000.0;  // a bright spot on the background: another surface, it is not paired
  std::string why;
  const auto f = laser_target_features(scan, TargetSearch{}, why);
  REQUIRE(f);
  CHECK(f->r0 == 80);
  TargetScan one = synthetic_scan({});
  one.intensities[125] = 500.0;
  CHECK_FALSE(laser_target_features(one, TargetSearch{}, why));
  CHECK(why.find("fewer than two reflector peaks") == 0);
  SyntheticTarget close;
  close.strip_right_m = -0.18;  // 2 cm apart: closer than the legs can be
  CHECK_FALSE(laser_target_features(synthetic_scan(close), TargetSearch{}, why));
  CHECK(why.find("no two peaks") == 0);
}

TEST_CASE("a non-finite or negative intensity is rejected, a non-finite range is a reading to skip",
          "[ALG-target-laser-features][analytic]") {
  using fovx::test::rejected_argument;
  std::string why;
  for (const double bad : {static_cast<double>(NAN), static_cast<double>(INFINITY), -1.0}) {
    TargetScan scan = synthetic_scan({});
    scan.intensities[3] = bad;
    CHECK(rejected_argument([&] { laser_target_features(scan, TargetSearch{}, why); }) == "scan.intensities");
  }
  TargetScan scan = synthetic_scan({});
  scan.angular_step_rad = NAN;
  CHECK(rejected_argument([&] { laser_target_features(scan, TargetSearch{}, why); }) == "scan.angular_step_rad");
  TargetScan gap = synthetic_scan({});
  gap.ranges_m[3] = NAN;  // REP-117: no valid measurement, far from the target
  CHECK(laser_target_features(gap, TargetSearch{}, why));
}

TEST_CASE("on tilted targets E and F are the feet of U0 and U1 on a line through the points between",
          "[ALG-target-laser-features][property]") {
  rc::prop("random depth, tilt and strips", [] {
    SyntheticTarget t;
    t.depth_m = *test::uniform(1.0, 4.0);
    t.tilt = *test::uniform(-0.8, 0.8);
    t.half_width_m = *test::uniform(0.3, 0.6);
    t.strip_left_m = *test::uniform(-0.25, -0.05);
    t.strip_right_m = *test::uniform(0.05, 0.25);
    const TargetScan scan = synthetic_scan(t);
    std::string why;
    const auto f = laser_target_features(scan, TargetSearch{}, why);
    RC_ASSERT(f.has_value());
    RC_ASSERT(f->d0 <= f->r0 && f->r0 < f->r1 && f->r1 <= f->d1);
    for (const Vec3* p : {&f->E, &f->F}) RC_ASSERT((*p - f->line.m0).cross(f->line.n).norm() < 1e-9);
    RC_ASSERT(std::abs((f->U0 - f->E).dot(f->line.n)) < 1e-9);
    RC_ASSERT((f->U0 - beam_point(scan, f->r0)).norm() < 1e-12);
    RC_ASSERT(f->line_rms_m < 1e-9);  // a flat target without noise
  });
}

TEST_CASE("on the simulated calibration views E and F lie near the true crossings of the legs", "[ALG-target-laser-features][analytic]") {
  const auto s = sim::prepared_scenario(sim::load_scenario(FOVX_SOURCE_DIR "/fixtures/scenarios/calib-target.json"), {});
  const auto scans = sim::simulate_scans(s, 0);
  const auto& target = s.scene.targets.front();
  int found = 0;
  for (std::size_t k = 0; k < scans.size(); ++k) {
    TargetScan scan{{}, {}, s.laser.first_beam_angle_rad, s.laser.angular_step_rad};
    for (const auto& r : scans[k].readings) {
      scan.ranges_m.push_back(r.range_m);
      scan.intensities.push_back(r.intensity);
    }
    std::string why;
    const auto f = laser_target_features(scan, TargetSearch{}, why);
    if (!f) {
      WARN("view " << k << ": " << why);
      continue;
    }
    ++found;
    // The true crossing of the left leg (base left → apex) with the scan plane, in l.
    const Mat4 T_l_from_t = inverse_transform(transform_o_from_b(s.trajectory.stations[k].pose) * s.truth.T_b_from_l()) * target.T_o_from_t;
    const auto crossing = [&](double x0) {
      const Vec3 p = transform_point(T_l_from_t, Vec3(x0, 0, 0)), q = transform_point(T_l_from_t, Vec3(0, target.height_m, 0));
      return Vec3(p + (p.y() / (p.y() - q.y())) * (q - p));
    };
    const Vec3 left = crossing(-0.5 * target.base_m), right = crossing(0.5 * target.base_m);
    const bool left_is_E = left.x() < right.x();
    CHECK((f->E - (left_is_E ? left : right)).norm() < 0.02);
    CHECK((f->F - (left_is_E ? right : left)).norm() < 0.02);
  }
  CHECK(found >= 27);  // of 30
}

TEST_CASE("a target hit at grazing incidence is a degenerate view, skipped with the reason", "[ALG-target-laser-features][analytic]") {
  // z = 2 + tilt·x: the line's direction is (1, 0, tilt)/√(1 + tilt²) and the beam to its centre (x ≈ 0)
  // runs along z, so the incidence is atan(tilt): 71.57° for tilt 3 (found), 78.69° for tilt 5 (above
  // the default 75°).
  SyntheticTarget t;
  t.half_width_m = 0.3;
  t.strip_left_m = -0.05;
  t.strip_right_m = 0.05;
  t.tilt = 3.0;
  std::string why;
  const auto found = laser_target_features(synthetic_scan(t), TargetSearch{}, why);
  REQUIRE(found);
  CHECK(found->incidence_deg == Approx(std::atan(3.0) * 180.0 / M_PI).margin(1.0));
  t.tilt = 5.0;
  CHECK_FALSE(laser_target_features(synthetic_scan(t), TargetSearch{}, why));
  CHECK(why.find("degenerate view") != std::string::npos);
}

TEST_CASE("beam angles beyond ±π are named by the first angle or the step that puts them there", "[ALG-target-laser-features][bad-input]") {
  using fovx::test::rejected_argument;
  // Named by the inputs, not by point_l_line_scanner's parameter, beam_angle_rad.
  std::string why;
  TargetScan first = synthetic_scan({});
  first.first_beam_angle_rad = 1e308;
  CHECK(rejected_argument([&] { laser_target_features(first, TargetSearch{}, why); }) == "scan.first_beam_angle_rad");
  TargetScan step = synthetic_scan({});
  step.angular_step_rad = 1e308;
  CHECK(rejected_argument([&] { laser_target_features(step, TargetSearch{}, why); }) == "scan.angular_step_rad");
  // Only the last beam leaves [−π, π]: the step is named, with the first angle in its message.
  TargetScan past_pi = synthetic_scan({});
  const double n_minus_1 = static_cast<double>(past_pi.ranges_m.size() - 1);
  past_pi.first_beam_angle_rad = 0.0;
  past_pi.angular_step_rad = 0.999 * std::numbers::pi / n_minus_1;
  CHECK(rejected_argument([&] { laser_target_features(past_pi, TargetSearch{}, why); }) == "(nothing rejected)");
  past_pi.angular_step_rad = 1.001 * std::numbers::pi / n_minus_1;
  CHECK(rejected_argument([&] { laser_target_features(past_pi, TargetSearch{}, why); }) == "scan.angular_step_rad");
}
