#include "map/octree_integration.hpp"

#include <cmath>

#include "core/invalid_argument.hpp"
#include "map/occupancy.hpp"

namespace fovx {

void configure_clamping(octomap::OcTree& tree, bool clamping) {
  tree.setClampingThresMin(clamping ? 0.1192 : 1e-12);
  tree.setClampingThresMax(clamping ? 0.971 : 1.0 - 1e-12);
}

octomap::OcTreeKey octree_key(const CellIndex& key) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(key.x()), static_cast<octomap::key_type>(key.y()),
                            static_cast<octomap::key_type>(key.z()));
}

bool inside_octree_cube(double coordinate_m, double resolution_m) {
  return std::abs(coordinate_m) < 32768.0 * resolution_m;  // false for NaN and ±inf too
}

bool inside_octree_cube(const Vec3& p_m, double resolution_m) {
  return inside_octree_cube(p_m.x(), resolution_m) && inside_octree_cube(p_m.y(), resolution_m) &&
         inside_octree_cube(p_m.z(), resolution_m);
}

namespace {

// OctoMap's prune() stops at the first depth where it prunes nothing; this visits every node.
void prune_from_leaves(octomap::OcTree& tree, octomap::OcTreeNode* node) {
  if (!tree.nodeHasChildren(node)) return;
  for (unsigned int child = 0; child < 8; ++child) {
    if (tree.nodeChildExists(node, child)) prune_from_leaves(tree, tree.getNodeChild(node, child));
  }
  tree.pruneNode(node);
}

}  // namespace

void settle_inner_nodes(octomap::OcTree& tree) {
  tree.updateInnerOccupancy();
  if (tree.getRoot() != nullptr) prune_from_leaves(tree, tree.getRoot());
}

void integrate_updates(octomap::OcTree& tree, const std::vector<CellUpdate>& updates, const IntegrationOptions& options) {
  integrate_updates_visiting(tree, updates, options, [](const octomap::OcTreeKey&, const octomap::OcTreeNode&) {});
}

}  // namespace fovx
