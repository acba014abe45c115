#include "validation/detection_curves.hpp"

#include <algorithm>

#include "core/invalid_argument.hpp"

namespace fovx {

double printed_d_prime_s_f(const DetectionRow& row) {
  const auto n_t = static_cast<double>(row.t_f.n_tr);
  if (row.t_f.n_tr < 1 || row.t_f.n_tr >= row.s_f.n) throw InvalidArgument("row.t_f.n_tr", "must lie in [1, n)");
  return static_cast<double>(row.s_f.n_hi) / n_t - static_cast<double>(row.s_f.n_fa) / (static_cast<double>(row.s_f.n) - n_t);
}

std::vector<DetectionRow> detection_curves(const std::vector<IncrementCells>& increments, const ValidationSignals& signals,
                                           int tree_height) {
  if (tree_height < 1 || tree_height > 16) throw InvalidArgument("tree_height", "must lie in [1, 16]");
  if (!std::includes(signals.ot_s.keys.begin(), signals.ot_s.keys.end(), signals.ot_t.keys.begin(), signals.ot_t.keys.end())) {
    throw InvalidArgument("signals.ot_s", "does not hold every occupied cell of OT_T: n_Pl would not be the plane's hits");
  }
  const long long n = 1LL << (3 * tree_height);
  std::vector<DetectionRow> rows;
  rows.reserve(increments.size());
  for (const IncrementCells& inc : increments) {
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
