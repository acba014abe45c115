#pragma once
// Two OcTrees compared cell by cell at leaf depth, by key (§4.6.2, Table 4.3): the contingency tables of
// the validation count cells, and a pruned leaf stands for every cell it covers, however differently
// the two trees pruned.

#include <octomap/OcTree.h>
#include <functional>
#include <memory>
#include <optional>

namespace fovx {

/// A region in which both trees are uniform: one node of depth `depth` (16 = a single leaf-depth cell),
/// covering `cells` = 8^(16 − depth) cells, with each tree's log-odds there (nullopt: unknown).
struct CellRegion {
  octomap::OcTreeKey key;  ///< the node's key (OctoMap's key of its centre at that depth)
  unsigned depth = 16;
  long long cells = 1;
  std::optional<float> log_odds_a;
  std::optional<float> log_odds_b;
};

/// Calls visit for every region known to at least one tree, the regions together covering exactly the
/// cells either tree knows, each once, in depth-first child order. The trees must have the same
/// resolution (InvalidArgument naming b otherwise) — OctoMap trees of one resolution share their root.
void for_each_known_region(const octomap::OcTree& a, const octomap::OcTree& b, const std::function<void(const CellRegion&)>& visit);

/// Calls visit with the key of every leaf-depth cell of the region.
void for_each_cell_key(const CellRegion& region, const std::function<void(const octomap::OcTreeKey&)>& visit);

/// The number of leaf-depth cells a tree knows (pruned leaves expanded), and of those occupied (as
/// OctoMap's isNodeOccupied: log-odds at or above the tree's threshold, l(0.5) = 0 by default).
struct KnownCellCounts {
  long long known = 0;
  long long occupied = 0;
};

KnownCellCounts known_cell_counts(const octomap::OcTree& tree);

/// The cells occupied in a (log-odds at or above a's threshold) that b does not hold occupied, with a's
/// log-odds, in a tree of a's resolution: what a knows beyond b (the fused map beyond the laser-only one).
std::unique_ptr<octomap::OcTree> occupied_only_in(const octomap::OcTree& a, const octomap::OcTree& b);

}  // namespace fovx
