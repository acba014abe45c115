#include "fovx/fusion/pseudo_measurements.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <string>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/sensors/laser_beam.hpp"

namespace fovx {
namespace {

// The first-echo rule per column: the nearer range wins, then the upper pixel, then the real measurement.
bool wins(const Seed& a, const Seed& b) {
  if (a.range_m != b.range_m) return a.range_m < b.range_m;
  if (a.pixel.v != b.pixel.v) return a.pixel.v < b.pixel.v;
  return a.real && !b.real;
}

// A seed offered to the columns first_u … last_u of its row.
struct ColumnRun {
  int first_u = 0;
  int last_u = 0;
  Seed seed;
};

// The columns a spot offers its range to: its own pixel as the real measurement, and every column whose
// centre its image covers as pseudo-measurements. The pseudo run may include the own pixel, where the
// real measurement of the same range and row wins.
void add_runs_of(const TailPoint& point, const Pixel& pixel, const SpotProjection& spot, std::vector<ColumnRun>& runs) {
  runs.push_back(ColumnRun{pixel.u, pixel.u, Seed{pixel, point.range_m, true}});
  const double w = beam_diameter_far_field_m(spot.divergence_full_angle_rad, point.range_m);
  const double rho = spot.focal_length_px * w / (2.0 * point.z_c_m);
  // Clamped to the image before the conversion to int: a far spot may reach beyond int's range.
  const double q_u = point.q_px.x();
  const double first = std::max(0.0, std::ceil(q_u - rho)), last = std::min(spot.width_px - 1.0, std::floor(q_u + rho));
  if (first <= last) runs.push_back(ColumnRun{static_cast<int>(first), static_cast<int>(last), Seed{pixel, point.range_m, false}});
}

// Marks the run's columns as taken in `taken` (disjoint, non-adjacent intervals, start → end) and returns the
// parts of it that were free. Every interval is merged away at most once, so n calls cost O(n log n).
std::vector<ColumnRun> claim_free_parts(std::map<int, int>& taken, const ColumnRun& run) {
  std::vector<ColumnRun> parts;
  auto it = taken.upper_bound(run.first_u);
  if (it != taken.begin() && std::prev(it)->second >= run.first_u - 1) --it;
  int next_free = run.first_u, merged_first = run.first_u, merged_last = run.last_u;
  while (it != taken.end() && it->first <= run.last_u + 1) {
    if (it->first > next_free) parts.push_back(ColumnRun{next_free, it->first - 1, run.seed});
    next_free = std::max(next_free, it->second + 1);
    merged_first = std::min(merged_first, it->first);
    merged_last = std::max(merged_last, it->second);
    it = taken.erase(it);
  }
  if (next_free <= run.last_u) parts.push_back(ColumnRun{next_free, run.last_u, run.seed});
  taken.emplace(merged_first, merged_last);
  return parts;
}

}  // namespace

std::vector<Seed> column_seeds(const std::vector<TailPoint>& tail, const SpotProjection& spot) {
  require_positive(spot.focal_length_px, "focal_length_px");
  if (spot.width_px < 1) throw InvalidArgument("width_px", "must be ≥ 1");
  if (spot.height_px < 1) throw InvalidArgument("height_px", "must be ≥ 1");
  std::vector<ColumnRun> offered;
  for (std::size_t i = 0; i < tail.size(); ++i) {
    const std::string name = "tail[" + std::to_string(i) + "]";
    require_finite(tail[i].q_px, name + ".q_px");
    require_positive(tail[i].range_m, name + ".range_m");
    require_positive(tail[i].z_c_m, name + ".z_c_m");
    const auto pixel = edge_pixel(tail[i].q_px, spot.width_px, spot.height_px);
    if (pixel) add_runs_of(tail[i], *pixel, spot, offered);
  }
  // The runs in the first-echo order, each column kept by the first run that reaches it: O(n log n + columns),
  // where offering every covered column to a per-column map cost points × spot widths.
  std::stable_sort(offered.begin(), offered.end(), [](const ColumnRun& a, const ColumnRun& b) { return wins(a.seed, b.seed); });
  std::map<int, int> taken;
  std::vector<ColumnRun> kept;
  for (const ColumnRun& run : offered) {
    for (const ColumnRun& part : claim_free_parts(taken, run)) kept.push_back(part);
  }
  std::sort(kept.begin(), kept.end(), [](const ColumnRun& a, const ColumnRun& b) { return a.first_u < b.first_u; });
  std::vector<Seed> seeds;
  for (const ColumnRun& run : kept) {
    for (int u = run.first_u; u <= run.last_u; ++u) seeds.push_back(Seed{Pixel{u, run.seed.pixel.v}, run.seed.range_m, run.seed.real});
  }
  return seeds;
}

}  // namespace fovx
