// The laser simulator: footprint, first-echo evaluation by hand (EQ-2.18), edge hits (§3.1.3), and a
// moving scanner's scan of a wall with and without the per-beam poses of EQ-2.20.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>

#include "fovx/geometry/motion_compensation.hpp"
#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/geometry/rotation.hpp"
#include "fovx/sensors/scan_geometry.hpp"
#include "fovx/sim/laser_simulator.hpp"
#include "fovx/sim/trajectory.hpp"
#include "support/geometry_generators.hpp"
#include "support/tolerances.hpp"

namespace {

using namespace fovx;
using namespace fovx::sim;

// A wall across the x axis at distance x_m with remission rho.
Scene wall_scene(double x_m, double rho) {
  Scene scene;
  scene.materials.push_back(Material{"wall", rho, 0.5, {}, {}, 0});
  scene.boxes.push_back(Box{Vec3(x_m + 0.5, 0, 0), Vec3(0.5, 500, 500), 0.0, 0});
  return scene;
}

LaserSimulatorParameters single_ray_config() {
  LaserSimulatorParameters c;
  c.footprint_rings = 0;
  c.intensity_scale = 1000.0;
  c.detection_threshold = 1.0;
  return c;
}

const Ray kAlongX{Vec3::Zero(), Vec3::UnitX()};

}  // namespace

TEST_CASE("the footprint's weights sum to one and are symmetric about the axis", "[sim][property]") {
  rc::prop("rings 0…8", [] {
    const int rings = *rc::gen::inRange(0, 9);
    const auto pattern = footprint_pattern(rings, *test::uniform(0.5, 3));
    RC_ASSERT(pattern.size() == static_cast<std::size_t>(1 + 3 * rings * (rings + 1)));
    double total = 0.0;
    Vec2 centroid = Vec2::Zero();
    for (const auto& s : pattern) {
      total += s.weight;
      centroid += s.weight * s.radius * Vec2(std::cos(s.angle_rad), std::sin(s.angle_rad));
    }
    RC_ASSERT(std::abs(total - 1.0) < 1e-12);
    RC_ASSERT(centroid.norm() < 1e-12);
  });
}

TEST_CASE("one ray on a wall: its range and k·ρ·cos Θ / Z² (EQ-2.18)", "[sim][analytic]") {
  const LaserSimulatorParameters c = single_ray_config();
  const auto pattern = footprint_pattern(0, 1.5);
  const Echo straight = first_echo(wall_scene(4.0, 0.8), c, pattern, kAlongX, Vec3::UnitY());
  REQUIRE(straight.detected);
  CHECK(straight.range_m == fovx::test::near_exact(4.0));
  CHECK(straight.intensity == fovx::test::near_exact(1000.0 * 0.8 / 16.0));
  const double angle = 60.0 * test::kPi / 180.0;  // the wall seen at 60° incidence, 4/cos 60° = 8 m away
  const Echo oblique =
      first_echo(wall_scene(4.0, 0.8), c, pattern, Ray{Vec3::Zero(), Vec3(std::cos(angle), std::sin(angle), 0)}, Vec3::UnitZ());
  REQUIRE(oblique.detected);
  CHECK(oblique.range_m == fovx::test::near_exact(8.0));
  CHECK(oblique.intensity == fovx::test::near_exact(1000.0 * 0.8 * 0.5 / 64.0));
  CHECK_FALSE(first_echo(wall_scene(40.0, 0.8), c, pattern, kAlongX, Vec3::UnitY()).detected);  // beyond 30 m
  CHECK_FALSE(first_echo(wall_scene(4.0, 0.01), c, pattern, kAlongX, Vec3::UnitY()).detected);  // 0.625 < 1
}

TEST_CASE("an edge hit reports the foreground, weaker than a full hit, until it falls below the threshold", "[sim][analytic]") {
  // A foreground half-plane y ≥ y_edge at 4 m before a wall at 7 m; the beam axis at y = 0.
  LaserSimulatorParameters c;
  c.divergence_full_angle_rad = 0.01;
  c.footprint_rings = 4;
  c.intensity_scale = 1000.0;
  c.detection_threshold = 1.0;
  const auto pattern = footprint_pattern(c.footprint_rings, c.footprint_extent);
  const auto scene_with_edge_at = [](double y_edge) {
    Scene s = wall_scene(7.0, 0.8);
    s.boxes.push_back(Box{Vec3(4.05, y_edge + 50, 0), Vec3(0.05, 50, 50), 0.0, 0});
    return s;
  };
  const double full = 1000.0 * 0.8 / 16.0;  // 50: the whole spot on the foreground
  const Echo on = first_echo(scene_with_edge_at(-1.0), c, pattern, kAlongX, Vec3::UnitY());
  const Echo half = first_echo(scene_with_edge_at(0.001), c, pattern, kAlongX, Vec3::UnitY());
  const Echo tail = first_echo(scene_with_edge_at(0.025), c, pattern, kAlongX, Vec3::UnitY());
  const Echo off = first_echo(scene_with_edge_at(1.0), c, pattern, kAlongX, Vec3::UnitY());
  CHECK(on.range_m == Approx(4.0).margin(1e-4));
  CHECK(on.intensity == Approx(full).epsilon(1e-3));
  CHECK(half.range_m == Approx(4.0).margin(1e-3));  // the object looks larger: a beam half off still sees it
  CHECK(half.intensity < 0.6 * full);
  CHECK(half.intensity > 0.3 * full);
  // 2.5 cm off axis is beyond the spot's 1/e² radius of 2 cm at 4 m: what is left of the foreground
  // lies below the threshold, and the echo of the wall is reported.
  CHECK(tail.range_m > 6.9);
  CHECK(off.range_m == Approx(7.0).margin(1e-3));
}

TEST_CASE("no echo, out of range and too close readings follow REP-117", "[sim][analytic]") {
  LaserSimulatorParameters c;
  c.beam_model.w_hit = 1.0;
  c.beam_model.w_short = c.beam_model.w_max = c.beam_model.w_rand = 0.0;
  Rng rng(1);
  CHECK(noisy_reading(c, Echo{}, rng).range_m == INFINITY);
  CHECK(noisy_reading(c, Echo{true, 0.05, 10.0}, rng).range_m == -INFINITY);
  c.beam_model.w_hit = 0.0;
  c.beam_model.w_max = 1.0;
  CHECK(noisy_reading(c, Echo{true, 5.0, 10.0}, rng).range_m == INFINITY);
}

TEST_CASE("a turning, moving scanner's raw scan of a wall is bent, the per-beam poses straighten it (EQ-2.20)", "[sim][finding]") {
  const double wall_x = 10.0;
  const Scene scene = wall_scene(wall_x, 0.8);
  LaserSimulatorParameters c;
  c.footprint_rings = 2;
  c.divergence_full_angle_rad = 0.01;
  c.beam_model.sigma_hit_m = 0.01;
  c.beam_model.w_hit = 1.0;
  c.beam_model.w_short = c.beam_model.w_max = c.beam_model.w_rand = 0.0;
  Trajectory trajectory;  // 10 m/s along the wall, yawing at up to 30°/s
  trajectory.duration_s = 1.0;
  trajectory.flight.velocity_o_m_s = Vec3(0, 10, 0);
  trajectory.flight.oscillations.push_back(Oscillation{Oscillation::Axis::yaw, 20.0 * test::kPi / 180.0, 4.0, 0.0});
  // The laser looks along b's x axis with its scan plane horizontal: l's z = b's x, l's x = b's y.
  Mat3 R_b_from_l;
  R_b_from_l << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  const Mat4 T_b_from_l = homogeneous_transform(R_b_from_l, Vec3::Zero());
  const PoseAt pose_at = [&](double t) {
    const NavigationSolution s = true_state_at(trajectory, t);
    return PoseAtTime{s.t_o_b_m, s.euler};
  };
  Rng rng(7);
  const SimulatedScan scan = simulate_scan(scene, c, pose_at, T_b_from_l, 0.0, rng);

  std::vector<TimedLaserPoint> points;
  LaserPlatform platform;
  platform.T_b_from_l = T_b_from_l;
  for (int i = 0; i < c.beam_count; ++i) {
    const double t = i * c.beam_time_increment_s;
    platform.navigation.push_back(true_state_at(trajectory, t));
    const double r = scan.readings[static_cast<std::size_t>(i)].range_m;
    if (std::isfinite(r)) {
      points.push_back({t, point_l_line_scanner(r, c.first_beam_angle_rad + i * c.angular_step_rad)});
    }
  }
  REQUIRE(points.size() > 300);
  const auto max_wall_distance = [&](const std::vector<Vec3>& p) {
    double worst = 0.0;
    for (const Vec3& q : p) worst = std::max(worst, std::abs(q.x() - wall_x));
    return worst;
  };
  const double compensated = max_wall_distance(points_o_motion_compensated(points, platform));
  const double single_pose = max_wall_distance(points_o_single_pose(points, platform, 0.0));
  INFO("max distance from the wall: compensated " << compensated << " m, one pose per scan " << single_pose << " m");
  CHECK(compensated < 5.0 * c.beam_model.sigma_hit_m);
  CHECK(single_pose > 20.0 * c.beam_model.sigma_hit_m);
}

TEST_CASE("the range noise follows the data sheet: σ near, a larger σ beyond the far limit", "[sim][statistical]") {
  LaserSimulatorParameters c = single_ray_config();
  c.beam_model = BeamModel{30.0, 0.01, 0.5, 1.0, 0.0, 0.0, 0.0};
  c.far_sigma_hit_m = 0.0167;
  c.far_noise_beyond_m = 10.0;
  Rng rng(42);
  const auto spread_at = [&](double range_m) {
    Echo echo;
    echo.detected = true;
    echo.range_m = range_m;
    echo.intensity = 100.0;
    double sum = 0.0, squares = 0.0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
      const double e = noisy_reading(c, echo, rng).range_m - range_m;
      sum += e;
      squares += e * e;
    }
    return std::sqrt(squares / n - (sum / n) * (sum / n));
  };
  CHECK(spread_at(5.0) == Approx(0.01).epsilon(0.03));
  CHECK(spread_at(9.9) == Approx(0.01).epsilon(0.03));
  CHECK(spread_at(20.0) == Approx(0.0167).epsilon(0.03));
  c.far_sigma_hit_m.reset();
  CHECK(spread_at(20.0) == Approx(0.01).epsilon(0.03));
}
