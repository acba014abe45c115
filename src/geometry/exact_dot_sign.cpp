#include "fovx/geometry/exact_dot_sign.hpp"

#include <cmath>

namespace fovx {
namespace {

// Adds b to the expansion e (increasing magnitude, nonoverlapping) exactly: Knuth's two-sum of each part
// with the running sum keeps its rounding error as a part.
void grow_expansion(std::vector<double>& e, double b) {
  double q = b;
  std::size_t kept = 0;
  for (std::size_t k = 0; k < e.size(); ++k) {
    const double sum = q + e[k];
    const double b_virtual = sum - q;
    const double error = (q - (sum - b_virtual)) + (e[k] - b_virtual);
    if (error != 0.0) e[kept++] = error;
    q = sum;
  }
  e.resize(kept);
  e.push_back(q);
}

}  // namespace

int exact_dot_sign(const std::vector<std::pair<double, double>>& terms) {
  std::vector<double> expansion;
  for (const auto& [a, b] : terms) {
    const double product = a * b;
    grow_expansion(expansion, std::fma(a, b, -product));
    grow_expansion(expansion, product);
  }
  for (auto part = expansion.rbegin(); part != expansion.rend(); ++part) {
    if (*part != 0.0) return *part > 0.0 ? 1 : -1;
  }
  return 0;
}

}  // namespace fovx
