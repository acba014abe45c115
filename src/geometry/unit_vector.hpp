#pragma once
// Unit vectors of vectors whose squared norm a double cannot hold: ‖v‖² overflows beyond about 10¹⁵⁴
// and loses precision below 10⁻¹⁵⁴ (spec/conventions.md, "Errors": a formula must not overflow where
// its value is a representable number).

#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace fovx {

/// Whether a squared norm is a normal double: then its square root is as exact as the vector.
inline bool squared_norm_is_normal(double n2) {
  return n2 >= std::numeric_limits<double>::min() && n2 <= std::numeric_limits<double>::max();
}

/// v/‖v‖, bit for bit Eigen's normalized() where ‖v‖² is a normal double; else scaled by the largest
/// component first (Eigen's stableNormalized()). The zero vector stays zero.
template <typename Vector>
Vector unit_vector(const Vector& v) {
  const double n2 = v.squaredNorm();
  if (squared_norm_is_normal(n2)) return v / std::sqrt(n2);
  return v.stableNormalized();
}

}  // namespace fovx
