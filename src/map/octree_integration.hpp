#pragma once
// spec: ALG-octree-integration (spec/2.5-occupancy.md) — folding measurements into an octomap::OcTree
// by eq. 2.61. The world model is OctoMap's tree; this is the one place that writes into it.

#include <octomap/OcTree.h>

#include <vector>

#include "fovx/map/occupancy.hpp"
#include "fovx/map/octree_path.hpp"
#include "fovx/map/ray_update.hpp"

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
/// such as the cells of a ray. OctoMap walks down twice from the root for each key: its search for a
/// leaf already clamped in the update's direction (then nothing changes and that node is returned),
/// then its recursive descent that expands pruned nodes and creates missing ones down to the leaf.
/// This walks once, along an OctreePath. Nothing else may change the tree while one of these lives.
/// spec: ALG-octree-integration
class LazyLeafUpdates {
public:
  explicit LazyLeafUpdates(octomap::OcTree& tree);
  /// The node as the update left it.
  octomap::OcTreeNode* updated_leaf(const octomap::OcTreeKey& key, float log_odds_update);
  /// The same for a key whose leaf at the leaves' depth is known to exist: no walk at all.
  octomap::OcTreeNode* updated_known_leaf(octomap::OcTreeNode& leaf, float log_odds_update);

private:
  octomap::OcTree& tree_;
  OctreePath path_;
};

/// Adds l(p) − l(p_0) to each cell's log-odds (eq. 2.61), in order. The probabilities come from
/// ray_update and lie in (0, 1), so every increment is finite.
/// With lazy_inner_nodes, known_leaves may hold for each update its cell's node at the leaves' depth,
/// found in this tree since its last pruning (an OctreePath's search ending at depth 16), or nullptr:
/// such a leaf is updated where it is, which is what OctoMap's walk down to it would do, as lazy
/// updates never delete a node.
/// spec: ALG-octree-integration
void integrate_updates(octomap::OcTree& tree, const std::vector<CellUpdate>& updates, const IntegrationOptions& options = {},
                       const std::vector<octomap::OcTreeNode*>& known_leaves = {});

}  // namespace fovx
