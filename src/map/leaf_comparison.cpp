#include "fovx/map/leaf_comparison.hpp"

#include "fovx/core/invalid_argument.hpp"

namespace fovx {
namespace {

using Node = octomap::OcTreeNode;

// One tree's side of a region: the node there (nullptr: unknown) and whether it is a leaf that covers
// the region as a whole (a leaf at this depth or an ancestor's).
struct Side {
  const Node* node = nullptr;
  bool uniform = true;
};

struct Walk {
  const octomap::OcTree& a;
  const octomap::OcTree& b;
  const std::function<void(const CellRegion&)>& visit;

  Side side(const octomap::OcTree& tree, const Node* node) const { return Side{node, node == nullptr || !tree.nodeHasChildren(node)}; }

  Side child(const octomap::OcTree& tree, const Side& s, unsigned i) const {
    if (s.uniform) return s;
    return side(tree, tree.nodeChildExists(s.node, i) ? tree.getNodeChild(s.node, i) : nullptr);
  }

  void region(const Side& sa, const Side& sb, const octomap::OcTreeKey& key, unsigned depth) const {
    if (sa.node == nullptr && sb.node == nullptr) return;
    if (sa.uniform && sb.uniform) {
      CellRegion r;
      r.key = key;
      r.depth = depth;
      r.cells = 1LL << (3 * (16 - depth));
      if (sa.node) r.log_odds_a = sa.node->getLogOdds();
      if (sb.node) r.log_odds_b = sb.node->getLogOdds();
      visit(r);
      return;
    }
    const auto offset = static_cast<octomap::key_type>(32768u >> (depth + 1));
    for (unsigned i = 0; i < 8; ++i) {
      octomap::OcTreeKey child_key;
      octomap::computeChildKey(i, offset, key, child_key);
      region(child(a, sa, i), child(b, sb, i), child_key, depth + 1);
    }
  }
};

}  // namespace

void for_each_known_region(const octomap::OcTree& a, const octomap::OcTree& b, const std::function<void(const CellRegion&)>& visit) {
  if (a.getResolution() != b.getResolution()) {
    throw InvalidArgument("b", "has resolution " + std::to_string(b.getResolution()) + " m, the first tree " +
                                   std::to_string(a.getResolution()) + " m: cells cannot be compared");
  }
  const Walk walk{a, b, visit};
  const octomap::OcTreeKey root(32768, 32768, 32768);
  walk.region(walk.side(a, a.getRoot()), walk.side(b, b.getRoot()), root, 0);
}

void for_each_cell_key(const CellRegion& region, const std::function<void(const octomap::OcTreeKey&)>& visit) {
  // A node of depth d covers the leaf keys key − 2^(15−d) … key + 2^(15−d) − 1 on each axis.
  const int half = region.depth < 16 ? 1 << (15 - region.depth) : 0;
  const int span = region.depth < 16 ? 2 * half : 1;
  for (int x = 0; x < span; ++x) {
    for (int y = 0; y < span; ++y) {
      for (int z = 0; z < span; ++z) {
        visit(octomap::OcTreeKey(static_cast<octomap::key_type>(region.key[0] - half + x),
                                 static_cast<octomap::key_type>(region.key[1] - half + y),
                                 static_cast<octomap::key_type>(region.key[2] - half + z)));
      }
    }
  }
}

KnownCellCounts known_cell_counts(const octomap::OcTree& tree) {
  KnownCellCounts counts;
  for_each_known_region(tree, tree, [&](const CellRegion& r) {
    counts.known += r.cells;
    if (*r.log_odds_a >= tree.getOccupancyThresLog()) counts.occupied += r.cells;
  });
  return counts;
}

std::unique_ptr<octomap::OcTree> occupied_only_in(const octomap::OcTree& a, const octomap::OcTree& b) {
  auto out = std::make_unique<octomap::OcTree>(a.getResolution());
  for_each_known_region(a, b, [&](const CellRegion& r) {
    if (!r.log_odds_a || *r.log_odds_a < a.getOccupancyThresLog()) return;
    if (r.log_odds_b && *r.log_odds_b >= b.getOccupancyThresLog()) return;
    for_each_cell_key(r, [&](const octomap::OcTreeKey& key) { out->setNodeValue(key, *r.log_odds_a, true); });
  });
  out->updateInnerOccupancy();
  return out;
}

}  // namespace fovx
