#pragma once
// spec: EQ-2.56 … EQ-2.63, EQ-3.6 (spec/2.5-occupancy.md, spec/3.2-free-marking.md) — cell states,
// log-odds, the Bayes update, parent aggregation and the size of a complete octree.

#include <array>
#include <cstdint>

namespace fovx {

/// The binary state of eq. 2.56 must be 0 (free) or 1 (occupied); anything else is rejected.
/// spec: EQ-2.56
int require_binary_state(int o_m);

/// The probabilistic state of eq. 2.57 must lie in [0, 1]; anything else is rejected.
/// spec: EQ-2.57
double require_occupancy_probability(double p_m);

/// l = ln(p/(1 − p)) for 0 < p < 1 (p = 0 or 1 would put ±∞ into the map: rejected).
/// spec: EQ-2.58
double log_odds(double p_m);

/// p = 1/(1 + e^(−l)), the inverse of EQ-2.58.
/// spec: EQ-2.58
double probability_from_log_odds(double l_m);

/// o = 1 when p_m > p_unknown, else 0 (p_unknown in (0, 1), 0.5 by default).
/// spec: EQ-2.59
int occupancy_decision(double p_m, double p_unknown = 0.5);

/// p_{1:t} from odds(p_{1:t}) = odds(p_{1:t−1})·odds(p_t)·odds(p_0)⁻¹, all probabilities in (0, 1).
/// Where the odds leave the normal doubles (a subnormal prior, two tiny factors) p_{1:t} is still a
/// number in [0, 1]: 1 where the quotient overflows, the log-odds form where the product underflows.
/// spec: EQ-2.60
double bayes_update_probability(double p_previous, double p_measurement, double p_prior);

/// l_{1:t} = l_{1:t−1} + l_t − l_0.
/// spec: EQ-2.61
double bayes_update_log_odds(double l_previous, double l_measurement, double l_prior);

/// The log-odds of the eight children of a node.
using ChildLogOdds = std::array<double, 8>;

/// L̄(n) = (1/8)·Σ L(n_i), the mean of the children's log-odds, as printed (ERR-2.22).
/// spec: EQ-2.62
double parent_log_odds_mean(const ChildLogOdds& children);

/// l̂(n) = max_i L(n_i).
/// spec: EQ-2.63
double parent_log_odds_max(const ChildLogOdds& children);

/// n = (N^(h+1) − 1)/(N − 1) nodes in a complete tree of height h with N children per node, exact in
/// integers; h with N^(h+1) ≥ 2⁶³ is rejected.
/// spec: EQ-3.6
std::uint64_t complete_tree_node_count(int height, int children_per_node = 8);

}  // namespace fovx
