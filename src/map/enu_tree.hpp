#pragma once
// spec/conventions.md, "Maps in ENU": the map of the o frame (x north, y east, z down) rewritten for
// tools that expect z up (octovis, RViz): x east, y north, z up. The rewrite is exact: it swaps x and y
// and mirrors z, which maps OctoMap's key cube onto itself (k_z → 65535 − k_z), so every node keeps
// its size and value and only changes place.

#include <octomap/OcTree.h>
#include <memory>

namespace fovx {

/// The same tree in ENU: every node of tree_ned at (x, y, z) is at (y, x, −z), with its log-odds, at
/// the same depth. Applied twice it gives the original tree.
std::unique_ptr<octomap::OcTree> tree_in_enu(const octomap::OcTree& tree_ned);

}  // namespace fovx
