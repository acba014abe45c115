#include "fovx/validation/cell_plane_cut.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/geometry/exact_dot_sign.hpp"
#include "fovx/geometry/power_of_two_scaling.hpp"

namespace fovx {

bool plane_cuts_cell(const Vec3& centre_m, double edge_m, const Vec3& plane_point_m, const Vec3& plane_normal) {
  require_finite(centre_m, "centre_m");
  require_positive(edge_m, "edge_m");
  require_finite(plane_point_m, "plane_point_m");
  require_finite(plane_normal, "plane_normal");
  const double largest_normal = plane_normal.cwiseAbs().maxCoeff();
  if (largest_normal == 0.0) throw InvalidArgument("plane_normal", "must not be zero");
  // The test |n·(c − m)| ≤ (d/2)·Σ|n_i| holds for every length of n, and for every common scale of the
  // lengths c, m and d: both are scaled by powers of two (exactly) so that no product overflows, and the
  // test is decided exactly, so that a plane touching a corner cuts the cell as the spec says (a unit
  // normal rounded it away, and ‖n‖² overflowed for |n| of 1e200 and vanished for 1e-200).
  const Vec3 n = times_power_of_two(plane_normal, -binary_exponent(largest_normal));
  const double largest_length = std::max({centre_m.cwiseAbs().maxCoeff(), plane_point_m.cwiseAbs().maxCoeff(), edge_m});
  const int length_shift = largest_length > 0x1p900 ? -binary_exponent(largest_length) : 0;
  const Vec3 c = times_power_of_two(centre_m, length_shift), m = times_power_of_two(plane_point_m, length_shift);
  const double d = std::ldexp(edge_m, length_shift);
  // The floating-point test decides wherever its rounding error cannot: |a − b| beyond a bound on the
  // error of both sides (each a few roundings of terms at most |n_i|·(|c_i| + |m_i|) and d·|n_i|, taken
  // generously, plus the smallest normal for underflow). Only near a tie is the sum formed exactly;
  // the exact path alone made the test about a thousand times slower.
  double reach = 0.0, offset = 0.0, magnitude = 0.0;
  for (int i = 0; i < 3; ++i) {
    reach += std::abs(n[i]);
    offset += n[i] * (c[i] - m[i]);
    magnitude += std::abs(n[i]) * (std::abs(c[i]) + std::abs(m[i]));
  }
  const double a = d * reach, b = 2.0 * std::abs(offset);
  const double bound = 32.0 * std::numeric_limits<double>::epsilon() * (a + 2.0 * magnitude) + 16.0 * std::numeric_limits<double>::min();
  if (a - b > bound) return true;
  if (b - a > bound) return false;
  // cut ⇔ d·Σ|n_i| − 2n·(c − m) ≥ 0 and d·Σ|n_i| + 2n·(c − m) ≥ 0, decided exactly.
  for (const double side : {1.0, -1.0}) {
    std::vector<std::pair<double, double>> terms;
    for (int i = 0; i < 3; ++i) {
      terms.emplace_back(d, std::abs(n[i]));
      terms.emplace_back(-2.0 * side * n[i], c[i]);
      terms.emplace_back(2.0 * side * n[i], m[i]);
    }
    if (exact_dot_sign(terms) < 0) return false;
  }
  return true;
}

}  // namespace fovx
