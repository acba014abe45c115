#include "fovx/sim/laser_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "fovx/sensors/intensity.hpp"
#include "fovx/sensors/scan_geometry.hpp"

namespace fovx::sim {
namespace {

// Sub-rays look a little beyond the maximum range, so that an echo just inside it is not cut in half
// (which would pull its range towards the sensor); an echo beyond the maximum range is no echo.
constexpr double kSubRayReach = 1.25;

struct SubReturn {
  double range_m;
  double power;
};

}  // namespace

std::vector<FootprintSample> footprint_pattern(int rings, double extent) {
  std::vector<FootprintSample> pattern{{0.0, 0.0, 0.25 * std::numbers::pi}};
  for (int k = 1; k <= rings; ++k) {
    const double r = extent * k / rings;
    const int n = 6 * k;
    for (int j = 0; j < n; ++j) {
      const double angle = 2.0 * std::numbers::pi * (j + 0.5 * (k % 2)) / n;
      pattern.push_back({r, angle, std::numbers::pi / 3.0 * std::exp(-2.0 * r * r)});
    }
  }
  double total = 0.0;
  for (const auto& s : pattern) total += s.weight;
  for (auto& s : pattern) s.weight /= total;
  return pattern;
}

Echo first_echo(const Scene& scene, const LaserSimulatorParameters& config, const std::vector<FootprintSample>& pattern,
                const Ray& beam_axis, const Vec3& perpendicular_o) {
  const Vec3 other = beam_axis.direction_o.cross(perpendicular_o);
  const double half_angle = 0.5 * config.divergence_full_angle_rad;
  std::vector<SubReturn> returns;
  returns.reserve(pattern.size());
  for (const FootprintSample& s : pattern) {
    const double spread = std::tan(s.radius * half_angle);
    const Vec3 offset = std::cos(s.angle_rad) * perpendicular_o + std::sin(s.angle_rad) * other;
    const Ray sub{beam_axis.origin_o_m, (beam_axis.direction_o + spread * offset).normalized()};
    const auto hit = first_hit(scene, sub, kSubRayReach * config.max_range_m);
    if (!hit) continue;
    const double cos_incidence = std::clamp(-hit->normal_o.dot(sub.direction_o), 0.0, 1.0);
    IntensityInputs in;
    in.scale = config.intensity_scale * s.weight;
    in.remission = scene.materials[static_cast<std::size_t>(hit->material)].remission;
    in.incidence_rad = std::acos(cos_incidence);
    in.range_m = hit->range_m;
    returns.push_back({hit->range_m, received_intensity(in)});
  }
  std::sort(returns.begin(), returns.end(), [](const SubReturn& a, const SubReturn& b) { return a.range_m < b.range_m; });
  std::size_t begin = 0;
  while (begin < returns.size()) {
    std::size_t end = begin + 1;
    while (end < returns.size() && returns[end].range_m - returns[end - 1].range_m < config.echo_separation_m) ++end;
    double power = 0.0, weighted_range = 0.0;
    for (std::size_t i = begin; i < end; ++i) {
      power += returns[i].power;
      weighted_range += returns[i].power * returns[i].range_m;
    }
    if (power >= config.detection_threshold && power > 0.0) {
      const double range = weighted_range / power;
      return range <= config.max_range_m ? Echo{true, range, power} : Echo{};
    }
    begin = end;
  }
  return Echo{};
}

BeamReading noisy_reading(const LaserSimulatorParameters& config, const Echo& echo, Rng& rng) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  // Every beam draws the same amount of randomness (two uniforms for the range, one normal for the
  // intensity), so whether one beam has an echo never shifts the noise of the next.
  double range_draw = 0.0;
  if (echo.detected) {
    BeamModel model = config.beam_model;
    if (config.far_sigma_hit_m && echo.range_m > config.far_noise_beyond_m) model.sigma_hit_m = *config.far_sigma_hit_m;
    range_draw = beam_model_sample(model, echo.range_m, rng);
  } else {
    rng.uniform01();
    rng.uniform01();
  }
  const double intensity_draw = rng.standard_normal();
  if (!echo.detected) return BeamReading{inf, 0.0};
  if (range_draw >= config.max_range_m) return BeamReading{inf, 0.0};
  const double intensity = std::max(0.0, echo.intensity * (1.0 + config.intensity_noise_relative * intensity_draw));
  if (range_draw < config.min_range_m) return BeamReading{-inf, intensity};
  return BeamReading{range_draw, intensity};
}

SimulatedScan simulate_scan(const Scene& scene, const LaserSimulatorParameters& config, const PoseAt& pose_b_at, const Mat4& T_b_from_l,
                            double t_start_s, Rng& rng) {
  const auto pattern = footprint_pattern(config.footprint_rings, config.footprint_extent);
  SimulatedScan scan;
  scan.t_start_s = t_start_s;
  for (int i = 0; i < config.beam_count; ++i) {
    const double t = t_start_s + i * config.beam_time_increment_s;
    const PoseAtTime pose = pose_b_at(t);
    const Mat4 T_o_from_l = transform_o_from_b(pose) * T_b_from_l;
    const Mat3 R = T_o_from_l.topLeftCorner<3, 3>();
    const double phi = config.first_beam_angle_rad + i * config.angular_step_rad;
    const Ray axis{T_o_from_l.topRightCorner<3, 1>(), R * point_l_line_scanner(1.0, phi)};
    const Vec3 in_plane = R * Vec3(std::cos(phi), 0.0, -std::sin(phi));
    const auto central = first_hit(scene, axis, config.max_range_m);
    scan.readings.push_back(noisy_reading(config, first_echo(scene, config, pattern, axis, in_plane), rng));
    scan.beam_poses_b.push_back(pose);
    scan.true_ranges_m.push_back(central ? central->range_m : std::numeric_limits<double>::infinity());
  }
  return scan;
}

}  // namespace fovx::sim
