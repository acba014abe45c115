#include "fovx/validation/detection_curves.hpp"

#include <algorithm>
#include <string>
#include <string_view>

#include "fovx/core/invalid_argument.hpp"

namespace fovx {

double printed_d_prime_s_f(const DetectionRow& row) {
  const auto n_t = static_cast<double>(row.t_f.n_tr);
  if (row.t_f.n_tr < 1 || row.t_f.n_tr >= row.s_f.n) throw InvalidArgument("row.t_f.n_tr", "must lie in [1, n)");
  return static_cast<double>(row.s_f.n_hi) / n_t - static_cast<double>(row.s_f.n_fa) / (static_cast<double>(row.s_f.n) - n_t);
}

namespace {

// The volume of 8^h leaves must hold every set it counts; the height is the input to blame, since the
// tables' n is made of it.
void require_volume_holds(long long n, const OccupiedCells& cells, std::string_view name) {
  if (cells.count() > n) {
    throw InvalidArgument("tree_height", "gives a volume of " + std::to_string(n) + " cells, fewer than the " +
                                             std::to_string(cells.count()) + " occupied cells of " + std::string(name));
  }
}

}  // namespace

std::vector<DetectionRow> detection_curves(const std::vector<IncrementCells>& increments, const ValidationSignals& signals,
                                           int tree_height) {
  if (tree_height < 1 || tree_height > 16) throw InvalidArgument("tree_height", "must lie in [1, 16]");
  if (!std::includes(signals.ot_s.keys.begin(), signals.ot_s.keys.end(), signals.ot_t.keys.begin(), signals.ot_t.keys.end())) {
    throw InvalidArgument("signals.ot_s", "does not hold every occupied cell of OT_T: n_Pl would not be the plane's hits");
  }
  const long long n = 1LL << (3 * tree_height);
  require_volume_holds(n, signals.ot_s, "signals.ot_s");
  if (signals.ot_g) require_volume_holds(n, *signals.ot_g, "signals.ot_g");
  std::vector<DetectionRow> rows;
  rows.reserve(increments.size());
  for (const IncrementCells& inc : increments) {
    require_volume_holds(n, inc.laser, "an increment's laser cells");
    require_volume_holds(n, inc.fused, "an increment's fused cells");
    DetectionRow row;
    row.scan = inc.scan;
    row.t_s = inc.t_s;
    row.t_l = contingency_table(inc.laser, signals.ot_t, n);
    row.t_f = contingency_table(inc.fused, signals.ot_t, n);
    row.s_f = contingency_table(inc.fused, signals.ot_s, n);
    if (signals.ot_g) {
      row.g_l = contingency_table(inc.laser, *signals.ot_g, n);
      row.g_f = contingency_table(inc.fused, *signals.ot_g, n);
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace fovx
