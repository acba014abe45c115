#include "map/map_measures.hpp"

#include <unordered_set>

#include "map/octree_integration.hpp"

namespace fovx {

LeafCounts leaf_counts(const octomap::OcTree& map) {
  LeafCounts counts;
  for (auto it = map.begin_leafs(), end = map.end_leafs(); it != end; ++it) {
    if (map.isNodeOccupied(*it)) ++counts.occupied;
    else ++counts.free;
  }
  return counts;
}

HoleCounts hole_counts(const octomap::OcTree& map, const std::vector<Vec3>& true_hit_points_o) {
  std::unordered_set<octomap::OcTreeKey, octomap::OcTreeKey::KeyHash> cells;
  for (const Vec3& p : true_hit_points_o) {
    octomap::OcTreeKey key;
    if (inside_octree_cube(p, map.getResolution()) && map.coordToKeyChecked(octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())), key)) {
      cells.insert(key);
    }
  }
  HoleCounts counts;
  counts.surface_cells = static_cast<long long>(cells.size());
  for (const auto& key : cells) {
    const octomap::OcTreeNode* node = map.search(key);
    if (node == nullptr || !map.isNodeOccupied(node)) ++counts.holes;
  }
  return counts;
}

}  // namespace fovx
