#include "map/octree_integration.hpp"

#include <algorithm>
#include <bit>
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

bool is_clamped_towards(const octomap::OcTree& tree, const octomap::OcTreeNode& node, float log_odds_update) {
  return (log_odds_update >= 0 && node.getLogOdds() >= tree.getClampingThresMaxLog()) ||
         (log_odds_update <= 0 && node.getLogOdds() <= tree.getClampingThresMinLog());
}

}  // namespace

LazyLeafUpdates::LazyLeafUpdates(octomap::OcTree& tree) : tree_(tree) {
  if (tree.getTreeDepth() != kMaxDepth) throw InvalidArgument("tree", "must have OctoMap's depth of 16");
}

octomap::OcTreeNode* LazyLeafUpdates::updated_leaf(const octomap::OcTreeKey& key, float log_odds_update) {
  // OctoMap creates the root itself (it is protected), and its change detection is not ours to replicate.
  if (tree_.getRoot() == nullptr || tree_.isChangeDetectionEnabled()) {
    path_end_ = -1;
    return tree_.updateNode(key, log_odds_update, true);
  }
  if (path_end_ < 0) {
    path_[0] = tree_.getRoot();
    path_end_ = 0;
  }
  const unsigned int differing_bits = (key[0] ^ last_key_[0]) | (key[1] ^ last_key_[1]) | (key[2] ^ last_key_[2]);
  int depth = std::min(path_end_, kMaxDepth - static_cast<int>(std::bit_width(differing_bits)));
  octomap::OcTreeNode* node = path_[depth];
  last_key_ = key;
  for (; depth < kMaxDepth; ++depth) {
    const unsigned int child = octomap::computeChildIdx(key, kMaxDepth - 1 - depth);
    if (!tree_.nodeChildExists(node, child)) break;
    node = path_[depth + 1] = tree_.getNodeChild(node, child);
  }
  path_end_ = depth;
  // As OctoMap's search: the path ends in a leaf (a pruned one above the leaves' depth too), or in a
  // node with other children, where nothing is found.
  const bool found = depth == kMaxDepth || !tree_.nodeHasChildren(node);
  if (found && is_clamped_towards(tree_, *node, log_odds_update)) return node;
  bool just_created = false;
  for (; depth < kMaxDepth; ++depth) {
    const unsigned int child = octomap::computeChildIdx(key, kMaxDepth - 1 - depth);
    bool created = false;
    if (!tree_.nodeChildExists(node, child)) {
      if (!tree_.nodeHasChildren(node) && !just_created) {
        tree_.expandNode(node);  // a pruned node: its eight children take its value
      } else {
        tree_.createNodeChild(node, child);
        created = true;
      }
    }
    just_created = created;
    node = path_[depth + 1] = tree_.getNodeChild(node, child);
  }
  path_end_ = kMaxDepth;
  tree_.updateNodeLogOdds(node, log_odds_update);
  return node;
}

void settle_inner_nodes(octomap::OcTree& tree) {
  tree.updateInnerOccupancy();
  if (tree.getRoot() != nullptr) prune_from_leaves(tree, tree.getRoot());
}

void integrate_updates(octomap::OcTree& tree, const std::vector<CellUpdate>& updates, const IntegrationOptions& options) {
  integrate_updates_visiting(tree, updates, options, [](const octomap::OcTreeKey&, const octomap::OcTreeNode&) {});
}

}  // namespace fovx
