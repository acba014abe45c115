#pragma once
// spec: ALG-octree-integration (spec/2.5-occupancy.md) — walking down OctoMap's tree to a cell, as
// OctoMap's search does, from where the walk to the previous cell parted instead of from the root.

#include <octomap/OcTree.h>

#include <array>

namespace fovx {

/// The nodes from the root towards the last key searched. The next search starts at the deepest node
/// the two keys share, so that the cells of a ray, neighbours in the tree, cost a step or two each
/// instead of sixteen. Valid while no node on the path is deleted: lazy updates only add nodes, but
/// pruning (settle_inner_nodes) deletes them, so a path must not outlive one.
class OctreePath {
public:
  static constexpr int kLeafDepth = 16;  // OctoMap's tree_depth

  explicit OctreePath(octomap::OcTree& tree);

  /// OctoMap's search(key): the leaf that holds the key (a pruned node above the leaves' depth, too), or
  /// nullptr when the walk ends at a node whose other children exist or the tree is empty.
  /// spec: ALG-octree-integration
  octomap::OcTreeNode* search(const octomap::OcTreeKey& key);

  /// Where the last search ended: the deepest existing node on the key's path and its depth (−1 and
  /// nullptr for an empty tree).
  int end_depth() const { return end_depth_; }
  octomap::OcTreeNode* end_node() const { return end_depth_ < 0 ? nullptr : nodes_[static_cast<std::size_t>(end_depth_)]; }

  /// Appends child, which the caller has just created (or expanded) below end_node() on the key's path.
  void extend(octomap::OcTreeNode* child);

private:
  octomap::OcTree& tree_;
  std::array<octomap::OcTreeNode*, kLeafDepth + 1> nodes_{};  ///< nodes_[k]: the node at depth k
  int end_depth_ = -1;
  octomap::OcTreeKey last_key_{0, 0, 0};
};

}  // namespace fovx
