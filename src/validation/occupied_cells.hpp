#pragma once
// spec: ALG-contingency-table, ALG-detection-curves (spec/4.6-validation.md) — the occupied cells of a
// tree at leaf depth as a sorted set of keys: the form in which the trees of every increment are kept,
// so that Table 4.3 of each against a signal known only after the flight is a merge of two sets.

#include <octomap/OcTree.h>
#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "fovx/geometry/types.hpp"
#include "fovx/validation/contingency_table.hpp"

namespace fovx {

/// Leaf-depth cells of one resolution, each as its OctoMap key packed into 48 bits, sorted, unique.
struct OccupiedCells {
  double resolution_m = 0.0;
  std::vector<std::uint64_t> keys;
  long long count() const { return static_cast<long long>(keys.size()); }
};

std::uint64_t packed_key(const octomap::OcTreeKey& key);
octomap::OcTreeKey unpacked_key(std::uint64_t packed);

/// The cells the tree holds occupied (isNodeOccupied), a pruned leaf standing for every cell it covers.
OccupiedCells occupied_cells(const octomap::OcTree& tree);

/// The cells holding at least one of the points (finite, inside the tree's range: an InvalidArgument
/// naming argument otherwise, the caller's name of the points); resolution_m > 0.
OccupiedCells cells_of_points(const std::vector<Vec3>& points_o, double resolution_m, std::string_view argument = "points_o");

/// The cells of a or b (one resolution: an InvalidArgument naming b otherwise).
OccupiedCells union_of(const OccupiedCells& a, const OccupiedCells& b);

/// The cells of a not in b (one resolution: an InvalidArgument naming b otherwise).
OccupiedCells difference_of(const OccupiedCells& a, const OccupiedCells& b);

/// The cells whose cube overlaps the axis-aligned box [min_o_m, max_o_m] (bounds may be infinite).
OccupiedCells cells_in_box(const OccupiedCells& cells, const Vec3& min_o_m, const Vec3& max_o_m);

/// Table 4.3 of test against signal over a volume of n cells (n ≥ both counts, naming n): the same
/// counts as contingency_table of the two trees (tested), from their occupied cells. One resolution
/// (naming signal otherwise).
/// spec: ALG-contingency-table
ContingencyTable contingency_table(const OccupiedCells& test, const OccupiedCells& signal, long long n);

/// A tree holding the cells at log_odds, for writing and viewing a signal (OT_S, OT_G).
std::unique_ptr<octomap::OcTree> tree_of(const OccupiedCells& cells, float log_odds);

}  // namespace fovx
