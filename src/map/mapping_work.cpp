#include "fovx/map/mapping_work.hpp"

#include <cmath>
#include <optional>
#include <string>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/text_table.hpp"

namespace fovx {

double ray_cell_steps_bound(const MappingWork& work) {
  const double step_m = std::ldexp(work.resolution_m, -work.extra_levels);
  return static_cast<double>(work.scans) * work.beams_per_scan * std::ceil(work.max_range_m / step_m);
}

namespace {

// The finest resolution whose bound passes, shown with three digits (rounded up), or nullopt when the
// scans' beams alone exceed the limit. A ray may cross ⌊limit / beams⌋ cells, so its step must reach
// max_range over that.
std::optional<double> finest_passing_resolution_m(const MappingWork& work) {
  const double beams = static_cast<double>(work.scans) * work.beams_per_scan;
  const double cells_a_ray = std::floor(kMaxRayCellSteps / beams);
  if (cells_a_ray < 1.0) return std::nullopt;
  const double finest_m = std::ldexp(work.max_range_m / cells_a_ray, work.extra_levels);
  const double unit = std::pow(10.0, std::floor(std::log10(finest_m)) - 2.0);
  // Checked as it is shown: the quotients' rounding may leave the shown value a cell over, and one unit
  // more is always enough.
  const auto shown = [](double value_m) { return std::stod(format_number(value_m, 3)); };
  MappingWork proposed = work;
  proposed.resolution_m = shown(std::ceil(finest_m / unit) * unit);
  if (ray_cell_steps_bound(proposed) > kMaxRayCellSteps) proposed.resolution_m = shown(proposed.resolution_m + unit);
  return proposed.resolution_m;
}

}  // namespace

void require_mapping_work_bounded(const MappingWork& work) {
  const double steps = ray_cell_steps_bound(work);
  if (steps <= kMaxRayCellSteps) return;
  const std::optional<double> needed_m = finest_passing_resolution_m(work);
  throw InvalidArgument(
      "resolution",
      "of " + format_number(work.resolution_m, 6) + " m makes " + std::to_string(work.scans) + " scans of " +
          std::to_string(work.beams_per_scan) + " beams up to " + format_number(work.max_range_m, 6) + " m long cross up to " +
          format_number(steps, 3) + " cells, more than fovx maps in one run (" + format_number(kMaxRayCellSteps, 3) + "); " +
          (needed_m ? "take " + format_number(*needed_m, 3) + " m or coarser, or fewer scans" : std::string("map fewer scans")));
}

void require_tree_within_limit(std::size_t node_count, const TreeLimit& limit) {
  if (node_count <= limit.max_nodes) return;
  throw InvalidArgument("resolution", "of " + format_number(limit.resolution_m, 6) + " m made the map's tree grow past " +
                                          format_number(static_cast<double>(limit.max_nodes), 3) + " nodes within " +
                                          std::to_string(limit.scans_mapped) + " scans, more than fovx maps in one run; " +
                                          "take a coarser resolution, or fewer scans");
}

}  // namespace fovx
