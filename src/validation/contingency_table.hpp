#pragma once
// spec: ALG-contingency-table (spec/4.6-validation.md) — Table 4.3: a test tree against a signal tree,
// cell by cell: hits, false alarms, misses and correct rejections.

#include <octomap/OcTree.h>

namespace fovx {

/// Table 4.3's counts over the cells of a volume of n cells.
struct ContingencyTable {
  long long n_hi = 0;  ///< occupied in the test and in the signal (hits)
  long long n_fa = 0;  ///< occupied in the test, not in the signal (false alarms)
  long long n_tr = 0;  ///< occupied in the signal
  long long n = 0;     ///< cells of the volume
  long long n_occ() const { return n_hi + n_fa; }
  long long misses() const { return n_tr - n_hi; }
  long long correct_rejections() const { return n - n_tr - n_fa; }
};

/// The volume n of the table.
enum class TableVolume {
  tree_leaves,   ///< 8^h, the leaves a tree of height h can hold, as printed (ERR-4.12, ERR-4.14)
  known_volume,  ///< the cells either tree knows (free or occupied): false alarms count
};

struct TableOptions {
  TableVolume volume = TableVolume::tree_leaves;
  int tree_height = 12;  ///< h of §4.6.2 (ERR-4.14), in [1, 16]
};

/// The table of test against signal, cell by cell at leaf depth by key (pruned nodes stand for all their
/// cells); occupied as OctoMap's isNodeOccupied, free and unknown both not occupied. The trees must have
/// one resolution (an InvalidArgument naming signal otherwise); a height outside [1, 16] names
/// options.tree_height.
/// spec: ALG-contingency-table
ContingencyTable contingency_table(const octomap::OcTree& test, const octomap::OcTree& signal, const TableOptions& options = {});

}  // namespace fovx
