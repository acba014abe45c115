#pragma once
// Measures of a finished map (§3.2.5): its leaves, and its holes against ground truth.

#include <octomap/OcTree.h>
#include <unordered_set>
#include <vector>

#include "fovx/geometry/types.hpp"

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

/// The distinct cells of a map's resolution that hold true surface points, gathered point by point (a
/// dataset's truth as it is read): their number grows with the surface seen, not with the flight.
class TrueSurfaceCells {
public:
  explicit TrueSurfaceCells(double resolution_m);
  /// Points outside the tree's cube are left out (no cell holds them).
  void add(const Vec3& true_hit_point_o);
  /// The cells and, of those, the ones map (of the same resolution) holds as free or unknown.
  HoleCounts holes_in(const octomap::OcTree& map) const;

private:
  octomap::OcTree keys_;  ///< empty: it only turns points into keys of the resolution
  std::unordered_set<octomap::OcTreeKey, octomap::OcTreeKey::KeyHash> cells_;
};

/// A hole is a cell that contains a true surface point hit by the laser but is not occupied in the map.
HoleCounts hole_counts(const octomap::OcTree& map, const std::vector<Vec3>& true_hit_points_o);

}  // namespace fovx
