#pragma once
// The sign of a sum of products of doubles, decided exactly: for predicates whose ties the spec decides
// (ALG-cell-plane-cut: a plane that touches a cell cuts it), where a rounding would flip the answer.

#include <utility>
#include <vector>

namespace fovx {

/// The sign (−1, 0 or +1) of Σ a_k·b_k over the pairs (a_k, b_k), taken as real numbers: each product
/// is split exactly into two doubles by fma (Dekker's two-product) and the parts are summed into a
/// nonoverlapping expansion (Shewchuk's grow-expansion, with zero elimination), whose largest nonzero
/// part has the sum's sign. Exact while no product overflows and none is so small that its rounding
/// error is subnormal (|a_k·b_k| above about 1e-290); the caller scales its inputs into that range.
int exact_dot_sign(const std::vector<std::pair<double, double>>& terms);

}  // namespace fovx
