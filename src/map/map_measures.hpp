#pragma once
// Measures of a finished map (§3.2.5, issue 6 item 5): its leaves, and its holes against ground truth.

#include <octomap/OcTree.h>
#include <vector>

#include "geometry/types.hpp"

namespace fovx {

struct LeafCounts {
  long long occupied = 0;  ///< leaves with p > 0.5 (OctoMap's occupancy threshold), pruned ones count once
  long long free = 0;
};

LeafCounts leaf_counts(const octomap::OcTree& map);

struct HoleCounts {
  long long surface_cells = 0;  ///< distinct cells holding at least one true surface point the laser hit
  long long holes = 0;          ///< of those, the cells the map holds as free or unknown
};

/// A hole is a cell that contains a true surface point hit by the laser but is not occupied in the map.
HoleCounts hole_counts(const octomap::OcTree& map, const std::vector<Vec3>& true_hit_points_o);

}  // namespace fovx
