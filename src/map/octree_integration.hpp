#pragma once
// spec: ALG-octree-integration (spec/2.5-occupancy.md) — folding measurements into an octomap::OcTree
// by eq. 2.61. The world model is OctoMap's tree; this is the one place that writes into it.

#include <octomap/OcTree.h>

#include <array>
#include <vector>

#include "map/occupancy.hpp"
#include "map/ray_update.hpp"

namespace fovx {

/// How the tree is updated.
struct IntegrationOptions {
  double prior = 0.5;  ///< p_0 of eq. 2.61; OctoMap starts every new cell at 0.5 regardless
  /// Leave the inner nodes (EQ-2.63's maxima) and the pruning for settle_inner_nodes: OctoMap's
  /// lazy_eval. The leaves are the same either way.
  bool lazy_inner_nodes = false;
};

/// What the updates of lazy_inner_nodes left undone: every inner node at the maximum of its children
/// and every node whose eight children are equal leaves pruned, from the leaves up. The tree is then the
/// one eager updates give, node for node (tests/map/occupancy_map_test.cpp compares the bytes).
void settle_inner_nodes(octomap::OcTree& tree);

/// Configures clamping on the tree: OctoMap's defaults, or thresholds so wide (1e-12 … 1 − 1e-12) that
/// nothing a test inserts reaches them.
void configure_clamping(octomap::OcTree& tree, bool clamping);

/// The OctoMap key of a cell index.
octomap::OcTreeKey octree_key(const CellIndex& key);

/// Whether OctoMap may key the coordinate: finite and inside the tree's cube of 2¹⁶ cells a side.
/// OctoMap's own check (coordToKeyChecked) first casts coordinate / resolution to int, which is
/// undefined beyond int's range; a coordinate must pass this before OctoMap sees it.
bool inside_octree_cube(double coordinate_m, double resolution_m);
bool inside_octree_cube(const Vec3& p_m, double resolution_m);

/// OctoMap's updateNode(key, log_odds_update, lazy_eval = true), node for node, for a sequence of keys
/// such as the cells of a ray. OctoMap descends twice from the root for each key: its search for a
/// leaf already clamped in the update's direction (then nothing changes and that node is returned),
/// then its recursive descent that expands pruned nodes and creates missing ones down to the leaf.
/// This descends once, and from the deepest node the key shares with the previous key's path: lazy
/// updates only ever add nodes, so that path stays valid. Nothing else may change the tree while one
/// of these lives.
/// spec: ALG-octree-integration
class LazyLeafUpdates {
 public:
  explicit LazyLeafUpdates(octomap::OcTree& tree);
  /// The node as the update left it.
  octomap::OcTreeNode* updated_leaf(const octomap::OcTreeKey& key, float log_odds_update);

 private:
  static constexpr int kMaxDepth = 16;  // OctoMap's tree_depth
  octomap::OcTree& tree_;
  std::array<octomap::OcTreeNode*, kMaxDepth + 1> path_{};  ///< path_[k]: the node at depth k towards last_key_
  int path_end_ = -1;  ///< the depth of the last node on the path; −1 for none
  octomap::OcTreeKey last_key_{0, 0, 0};
};

/// Adds l(p) − l(p_0) to each cell's log-odds (eq. 2.61), in order, and calls after_each(key, node) with
/// the node as the update left it (a template, so that the per-cell call costs nothing on the hot path).
/// spec: ALG-octree-integration
template <typename AfterEach>
void integrate_updates_visiting(octomap::OcTree& tree, const std::vector<CellUpdate>& updates,
                                const IntegrationOptions& options, AfterEach&& after_each) {
  const double prior_log_odds = log_odds(options.prior);
  LazyLeafUpdates lazy(tree);
  for (const CellUpdate& u : updates) {
    const octomap::OcTreeKey key = octree_key(u.key);
    const auto update = static_cast<float>(log_odds(u.p) - prior_log_odds);
    const octomap::OcTreeNode* node =
        options.lazy_inner_nodes ? lazy.updated_leaf(key, update) : tree.updateNode(key, update, false);
    after_each(key, *node);
  }
}

/// Adds l(p) − l(p_0) to each cell's log-odds (eq. 2.61), in order. The probabilities come from
/// ray_update and lie in (0, 1), so every increment is finite.
/// spec: ALG-octree-integration
void integrate_updates(octomap::OcTree& tree, const std::vector<CellUpdate>& updates, const IntegrationOptions& options = {});

}  // namespace fovx
