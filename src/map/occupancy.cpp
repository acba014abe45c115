#include "fovx/map/occupancy.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <numeric>
#include <string>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {
namespace {

void require_open_probability(double p, const char* argument) {
  require_in_range(p, 0.0, 1.0, argument);
  if (p == 0.0 || p == 1.0) throw InvalidArgument(argument, "must lie strictly inside (0, 1): its log-odds are infinite");
}

double odds(double p) { return p / (1.0 - p); }

// 1/(1 + e^(−l)), written for l < 0 as e^l/(1 + e^l) so that a tiny result keeps its relative precision.
double logistic(double l) {
  if (l >= 0.0) return 1.0 / (1.0 + std::exp(-l));
  const double e = std::exp(l);
  return e / (1.0 + e);
}

void require_finite_children(const ChildLogOdds& children) {
  for (double l : children) require_finite(l, "children");
}

}  // namespace

int require_binary_state(int o_m) {
  if (o_m != 0 && o_m != 1) throw InvalidArgument("o_m", "a binary cell state is 0 (free) or 1 (occupied)");
  return o_m;
}

double require_occupancy_probability(double p_m) {
  require_in_range(p_m, 0.0, 1.0, "p_m");
  return p_m;
}

double log_odds(double p_m) {
  require_open_probability(p_m, "p_m");
  return std::log(p_m / (1.0 - p_m));
}

double probability_from_log_odds(double l_m) {
  require_finite(l_m, "l_m");
  return 1.0 / (1.0 + std::exp(-l_m));
}

int occupancy_decision(double p_m, double p_unknown) {
  require_occupancy_probability(p_m);
  require_open_probability(p_unknown, "p_unknown");
  return p_m > p_unknown ? 1 : 0;
}

double bayes_update_probability(double p_previous, double p_measurement, double p_prior) {
  require_open_probability(p_previous, "p_previous");
  require_open_probability(p_measurement, "p_measurement");
  require_open_probability(p_prior, "p_prior");
  const double product = odds(p_previous) * odds(p_measurement);
  const double o = product / odds(p_prior);
  if (o > DBL_MAX) return 1.0;  // 1 − 1/(1 + o) rounds to 1
  if (product >= DBL_MIN) return o / (1.0 + o);
  // Two tiny factors underflow the product although the prior may bring p_{1:t} back to a normal
  // number; EQ-2.61's log-odds stay within ±1526 for every probability in (0, 1).
  return logistic(bayes_update_log_odds(log_odds(p_previous), log_odds(p_measurement), log_odds(p_prior)));
}

double bayes_update_log_odds(double l_previous, double l_measurement, double l_prior) {
  require_finite(l_previous, "l_previous");
  require_finite(l_measurement, "l_measurement");
  require_finite(l_prior, "l_prior");
  return l_previous + l_measurement - l_prior;
}

double parent_log_odds_mean(const ChildLogOdds& children) {
  require_finite_children(children);
  return std::accumulate(children.begin(), children.end(), 0.0) / 8.0;
}

double parent_log_odds_max(const ChildLogOdds& children) {
  require_finite_children(children);
  return *std::max_element(children.begin(), children.end());
}

std::uint64_t complete_tree_node_count(int height, int children_per_node) {
  if (children_per_node < 2) throw InvalidArgument("children_per_node", "must be at least 2");
  if (height < 0) throw InvalidArgument("height", "must be >= 0");
  std::uint64_t power = 1;  // N^(h+1)
  for (int i = 0; i <= height; ++i) {
    if (power > (std::uint64_t{1} << 62) / static_cast<std::uint64_t>(children_per_node)) {
      throw InvalidArgument("height",
                            "is too large for children_per_node = " + std::to_string(children_per_node) + ": N^(h+1) exceeds 2^62");
    }
    power *= static_cast<std::uint64_t>(children_per_node);
  }
  return (power - 1) / static_cast<std::uint64_t>(children_per_node - 1);
}

}  // namespace fovx
