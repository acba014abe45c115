#include "fovx/map/enu_tree.hpp"

namespace fovx {
namespace {

// OctoMap numbers a node's children by their key bits: 1 for x, 2 for y, 4 for z. Swapping x and y
// swaps the first two bits; mirroring z inverts the third.
unsigned int child_in_enu(unsigned int child) {
  const unsigned int x = child & 1u, y = (child >> 1) & 1u, z = (child >> 2) & 1u;
  return y | (x << 1) | ((1u - z) << 2);
}

void copy_children(const octomap::OcTree& from_tree, const octomap::OcTreeNode* from, octomap::OcTree& to_tree, octomap::OcTreeNode* to) {
  for (unsigned int child = 0; child < 8; ++child) {
    if (!from_tree.nodeChildExists(from, child)) continue;
    const octomap::OcTreeNode* source = from_tree.getNodeChild(from, child);
    octomap::OcTreeNode* target = to_tree.createNodeChild(to, child_in_enu(child));
    target->setLogOdds(source->getLogOdds());
    copy_children(from_tree, source, to_tree, target);
  }
}

// OctoMap makes a root only on the way to a leaf; the copy needs one of its own first.
class CopiedTree : public octomap::OcTree {
public:
  explicit CopiedTree(double resolution_m) : octomap::OcTree(resolution_m) {}
  octomap::OcTreeNode* new_root(float log_odds) {
    root = new octomap::OcTreeNode();
    root->setLogOdds(log_odds);
    tree_size = 1;
    size_changed = true;
    return root;
  }
};

}  // namespace

std::unique_ptr<octomap::OcTree> tree_in_enu(const octomap::OcTree& tree_ned) {
  auto enu = std::make_unique<CopiedTree>(tree_ned.getResolution());
  enu->setClampingThresMin(tree_ned.getClampingThresMin());
  enu->setClampingThresMax(tree_ned.getClampingThresMax());
  enu->setOccupancyThres(tree_ned.getOccupancyThres());
  enu->setProbHit(tree_ned.getProbHit());
  enu->setProbMiss(tree_ned.getProbMiss());
  const octomap::OcTreeNode* root = tree_ned.getRoot();
  if (root != nullptr) copy_children(tree_ned, root, *enu, enu->new_root(root->getLogOdds()));
  return enu;
}

}  // namespace fovx
