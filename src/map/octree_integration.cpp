#include "fovx/map/octree_integration.hpp"

#include <cmath>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/map/occupancy.hpp"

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

LazyLeafUpdates::LazyLeafUpdates(octomap::OcTree& tree) : tree_(tree), path_(tree) {}

octomap::OcTreeNode* LazyLeafUpdates::updated_leaf(const octomap::OcTreeKey& key, float log_odds_update) {
  // OctoMap creates the root itself (it is protected), and its change detection is not ours to replicate.
  if (tree_.getRoot() == nullptr || tree_.isChangeDetectionEnabled()) return tree_.updateNode(key, log_odds_update, true);
  octomap::OcTreeNode* found = path_.search(key);
  if (found != nullptr && is_clamped_towards(tree_, *found, log_odds_update)) return found;
  octomap::OcTreeNode* node = path_.end_node();
  bool just_created = false;
  for (int depth = path_.end_depth(); depth < OctreePath::kLeafDepth; ++depth) {
    const unsigned int child = octomap::computeChildIdx(key, OctreePath::kLeafDepth - 1 - depth);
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
    node = tree_.getNodeChild(node, child);
    path_.extend(node);
  }
  tree_.updateNodeLogOdds(node, log_odds_update);
  return node;
}

octomap::OcTreeNode* LazyLeafUpdates::updated_known_leaf(octomap::OcTreeNode& leaf, float log_odds_update) {
  if (!is_clamped_towards(tree_, leaf, log_odds_update)) tree_.updateNodeLogOdds(&leaf, log_odds_update);
  return &leaf;
}

void settle_inner_nodes(octomap::OcTree& tree) {
  tree.updateInnerOccupancy();
  if (tree.getRoot() != nullptr) prune_from_leaves(tree, tree.getRoot());
}

void integrate_updates(octomap::OcTree& tree, const std::vector<CellUpdate>& updates, const IntegrationOptions& options,
                       const std::vector<octomap::OcTreeNode*>& known_leaves) {
  if (!known_leaves.empty() && (!options.lazy_inner_nodes || known_leaves.size() != updates.size())) {
    throw InvalidArgument("known_leaves", "needs lazy_inner_nodes (eager updates prune) and one entry per update");
  }
  const double prior_log_odds = log_odds(options.prior);
  LazyLeafUpdates lazy(tree);
  // Most of a ray's cells share one probability (p_free before the hit): its log-odds are computed once
  // per run of equal values, which is the same value for every cell of the run.
  double run_p = std::nan("");
  float update = 0.0f;
  for (std::size_t k = 0; k < updates.size(); ++k) {
    const octomap::OcTreeKey key = octree_key(updates[k].key);
    if (!(updates[k].p == run_p)) {
      run_p = updates[k].p;
      update = static_cast<float>(log_odds(run_p) - prior_log_odds);
    }
    octomap::OcTreeNode* known = known_leaves.empty() ? nullptr : known_leaves[k];
    if (!options.lazy_inner_nodes) {
      tree.updateNode(key, update, false);
    } else if (known != nullptr) {
      lazy.updated_known_leaf(*known, update);
    } else {
      lazy.updated_leaf(key, update);
    }
  }
}

}  // namespace fovx
