#include "fovx/map/map_measures.hpp"

#include "fovx/map/octree_integration.hpp"

namespace fovx {

LeafCounts leaf_counts(const octomap::OcTree& map) {
  LeafCounts counts;
  for (auto it = map.begin_leafs(), end = map.end_leafs(); it != end; ++it) {
    if (map.isNodeOccupied(*it))
      ++counts.occupied;
    else
      ++counts.free;
  }
  return counts;
}

TrueSurfaceCells::TrueSurfaceCells(double resolution_m) : keys_(resolution_m) {}

void TrueSurfaceCells::add(const Vec3& p) {
  octomap::OcTreeKey key;
  if (inside_octree_cube(p, keys_.getResolution()) &&
      keys_.coordToKeyChecked(octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())), key)) {
    cells_.insert(key);
  }
}

HoleCounts TrueSurfaceCells::holes_in(const octomap::OcTree& map) const {
  HoleCounts counts;
  counts.surface_cells = static_cast<long long>(cells_.size());
  for (const auto& key : cells_) {
    const octomap::OcTreeNode* node = map.search(key);
    if (node == nullptr || !map.isNodeOccupied(node)) ++counts.holes;
  }
  return counts;
}

HoleCounts hole_counts(const octomap::OcTree& map, const std::vector<Vec3>& true_hit_points_o) {
  TrueSurfaceCells cells(map.getResolution());
  for (const Vec3& p : true_hit_points_o) cells.add(p);
  return cells.holes_in(map);
}

}  // namespace fovx
