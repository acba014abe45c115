#include "fusion/pseudo_measurements.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "core/invalid_argument.hpp"
#include "core/require.hpp"
#include "sensors/laser_beam.hpp"

namespace fovx {
namespace {

// The first-echo rule per column: the nearer range wins, then the upper pixel, then the real measurement.
bool wins(const Seed& a, const Seed& b) {
  if (a.range_m != b.range_m) return a.range_m < b.range_m;
  if (a.pixel.v != b.pixel.v) return a.pixel.v < b.pixel.v;
  return a.real && !b.real;
}

void offer(std::map<int, Seed>& by_column, const Seed& seed) {
  const auto [it, inserted] = by_column.try_emplace(seed.pixel.u, seed);
  if (!inserted && wins(seed, it->second)) it->second = seed;
}

}  // namespace

std::vector<Seed> column_seeds(const std::vector<TailPoint>& tail, const SpotProjection& spot) {
  require_positive(spot.focal_length_px, "focal_length_px");
  if (spot.width_px < 1) throw InvalidArgument("width_px", "must be ≥ 1");
  if (spot.height_px < 1) throw InvalidArgument("height_px", "must be ≥ 1");
  std::map<int, Seed> by_column;
  for (std::size_t i = 0; i < tail.size(); ++i) {
    const std::string name = "tail[" + std::to_string(i) + "]";
    require_finite(tail[i].q_px, name + ".q_px");
    require_positive(tail[i].range_m, name + ".range_m");
    require_positive(tail[i].z_c_m, name + ".z_c_m");
    const auto pixel = edge_pixel(tail[i].q_px, spot.width_px, spot.height_px);
    if (!pixel) continue;
    const double w = beam_diameter_far_field_m(spot.divergence_full_angle_rad, tail[i].range_m);
    const double rho = spot.focal_length_px * w / (2.0 * tail[i].z_c_m);
    offer(by_column, Seed{*pixel, tail[i].range_m, true});
    // Clamped to the image before the conversion to int: a far spot may reach beyond int's range.
    const double q_u = tail[i].q_px.x();
    const double first = std::max(0.0, std::ceil(q_u - rho)), last = std::min(spot.width_px - 1.0, std::floor(q_u + rho));
    if (first > last) continue;
    for (int u = static_cast<int>(first); u <= static_cast<int>(last); ++u) {
      if (u != pixel->u) offer(by_column, Seed{Pixel{u, pixel->v}, tail[i].range_m, false});
    }
  }
  std::vector<Seed> seeds;
  seeds.reserve(by_column.size());
  for (const auto& [u, seed] : by_column) seeds.push_back(seed);
  return seeds;
}

}  // namespace fovx
