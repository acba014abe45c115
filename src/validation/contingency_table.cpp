#include "fovx/validation/contingency_table.hpp"

#include <string>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/map/leaf_comparison.hpp"

namespace fovx {

ContingencyTable contingency_table(const octomap::OcTree& test, const octomap::OcTree& signal, const TableOptions& options) {
  if (options.tree_height < 1 || options.tree_height > 16) throw InvalidArgument("options.tree_height", "must lie in [1, 16]");
  if (test.getResolution() != signal.getResolution()) {
    throw InvalidArgument("signal", "has cells of " + std::to_string(signal.getResolution()) + " m, the test tree of " +
                                        std::to_string(test.getResolution()) + " m: no cell-by-cell table");
  }
  ContingencyTable t;
  long long known = 0;
  for_each_known_region(test, signal, [&](const CellRegion& r) {
    const bool in_test = r.log_odds_a && *r.log_odds_a >= test.getOccupancyThresLog();
    const bool in_signal = r.log_odds_b && *r.log_odds_b >= signal.getOccupancyThresLog();
    known += r.cells;
    if (in_signal) t.n_tr += r.cells;
    if (in_test && in_signal) t.n_hi += r.cells;
    if (in_test && !in_signal) t.n_fa += r.cells;
  });
  t.n = options.volume == TableVolume::known_volume ? known : 1LL << (3 * options.tree_height);
  if (t.n < known) {
    throw InvalidArgument("options.tree_height", "gives a volume of " + std::to_string(t.n) + " cells, fewer than the " +
                                                     std::to_string(known) + " cells the trees know");
  }
  return t;
}

}  // namespace fovx
