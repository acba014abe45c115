#include "fovx/map/octree_path.hpp"

#include <algorithm>
#include <bit>

#include "fovx/core/invalid_argument.hpp"

namespace fovx {

OctreePath::OctreePath(octomap::OcTree& tree) : tree_(tree) {
  if (tree.getTreeDepth() != kLeafDepth) throw InvalidArgument("tree", "must have OctoMap's depth of 16");
}

octomap::OcTreeNode* OctreePath::search(const octomap::OcTreeKey& key) {
  octomap::OcTreeNode* root = tree_.getRoot();
  if (root == nullptr) {
    end_depth_ = -1;
    return nullptr;
  }
  if (end_depth_ < 0 || nodes_[0] != root) {
    nodes_[0] = root;
    end_depth_ = 0;
  }
  // The keys agree in their leading bits down to the depth where their paths part.
  const unsigned int differing_bits = (key[0] ^ last_key_[0]) | (key[1] ^ last_key_[1]) | (key[2] ^ last_key_[2]);
  int depth = std::min(end_depth_, kLeafDepth - static_cast<int>(std::bit_width(differing_bits)));
  octomap::OcTreeNode* node = nodes_[static_cast<std::size_t>(depth)];
  last_key_ = key;
  for (; depth < kLeafDepth; ++depth) {
    const unsigned int child = octomap::computeChildIdx(key, kLeafDepth - 1 - depth);
    if (!tree_.nodeChildExists(node, child)) break;
    node = nodes_[static_cast<std::size_t>(depth + 1)] = tree_.getNodeChild(node, child);
  }
  end_depth_ = depth;
  return depth == kLeafDepth || !tree_.nodeHasChildren(node) ? node : nullptr;
}

void OctreePath::extend(octomap::OcTreeNode* child) {
  if (end_depth_ < 0 || end_depth_ >= kLeafDepth) throw InvalidArgument("child", "has no place below the path's end");
  nodes_[static_cast<std::size_t>(++end_depth_)] = child;
}

}  // namespace fovx
