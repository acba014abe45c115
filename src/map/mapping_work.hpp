#pragma once
// No equation: resource limits of fovx's (docs/mapping.md, "Limits"). Mapping costs one step a cell a
// ray crosses, and the tree holds at most a leaf a step, so a run's work and memory are bounded by its
// rays times their longest length in cells. The limits on a dataset's values (beam count, range) do not
// bound that product: a fine --resolution on an ordinary flight asked for days and ran out of memory.
// That bound is checked before a run; the tree's size, which it overestimates, while it runs.

#include <cstddef>

namespace fovx {

/// What a laser-only mapping run will integrate.
struct MappingWork {
  long long scans = 0;
  int beams_per_scan = 0;
  double max_range_m = 0.0;   ///< the laser's: no ray is longer
  double resolution_m = 0.5;  ///< of the map
  int extra_levels = 0;       ///< approach A inserts this many levels finer (d_in − d_out)
};

/// The most cell steps any run may take: the scenario limit's 5·10⁷ beams (sim/scenario.hpp, about 70
/// of the print's flights) at the Hokuyo's 30 m reach and the print's d_m = 0.5 m (§3.2.5). Any dataset
/// the simulator may write maps at the printed resolution; a finer map must be of fewer scans.
inline constexpr double kMaxRayCellSteps = 5e7 * 30.0 / 0.5;

/// scans × beams × ⌈max_range / (resolution / 2^extra_levels)⌉: no run steps through more cells.
double ray_cell_steps_bound(const MappingWork& work);

/// Throws an InvalidArgument naming resolution when ray_cell_steps_bound(work) exceeds kMaxRayCellSteps,
/// with the bound and the coarsest resolution that passes.
void require_mapping_work_bounded(const MappingWork& work);

/// The most nodes a map's tree may hold. The meadow's first 40 scans at 4 mm made 8.6·10⁷ leaves (about
/// 10⁸ nodes with the inner ones), a tree of 6.3 GB, and the run's peak resident memory was 18.6 GB:
/// 4·10⁷ nodes are a tree of about 2.5 GB and a run that fits a machine of 8 GB.
inline constexpr std::size_t kMaxTreeNodes = 40'000'000;

/// What a growing map is checked with: its cell size and scans so far (for the message), and the limit.
struct TreeLimit {
  double resolution_m = 0.5;
  long long scans_mapped = 0;
  std::size_t max_nodes = kMaxTreeNodes;
};

/// Throws an InvalidArgument naming resolution when a tree of node_count nodes holds more than
/// limit.max_nodes.
void require_tree_within_limit(std::size_t node_count, const TreeLimit& limit);

}  // namespace fovx
