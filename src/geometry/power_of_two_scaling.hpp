#pragma once
// Scaling by powers of two, which is exact: how predicates and directions are kept free of overflow
// and underflow for inputs of any magnitude (ALG-cell-plane-cut, ALG-search-axis).

#include <Eigen/Core>
#include <cmath>

namespace fovx {

/// The e of x = f·2^e with f in [0.5, 1) (0 for x = 0): x·2^-e lies in [0.5, 1).
inline int binary_exponent(double x) {
  int exponent = 0;
  std::frexp(x, &exponent);
  return exponent;
}

/// v·2^exponent, each component by ldexp: exact while the results stay normal, and without forming
/// 2^exponent, which overflows for the exponents a subnormal needs.
template <typename Vector>
Vector times_power_of_two(const Vector& v, int exponent) {
  return v.unaryExpr([exponent](double x) { return std::ldexp(x, exponent); });
}

}  // namespace fovx
