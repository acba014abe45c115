#include "fovx/validation/detection_measures.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {
namespace {

void require_counts(const ContingencyTable& t, long long min_n_tr) {
  if (t.n_tr < min_n_tr) throw InvalidArgument("n_tr", "must be at least " + std::to_string(min_n_tr));
  if (t.n <= t.n_tr) throw InvalidArgument("n", "must exceed n_tr");
  if (t.n_hi < 0 || t.n_hi > t.n_tr) throw InvalidArgument("n_hi", "must lie in [0, n_tr]");
  if (t.n_fa < 0 || t.n_fa > t.n - t.n_tr) throw InvalidArgument("n_fa", "must lie in [0, n - n_tr]");
}

// Acklam's coefficients for the central region and the tails.
constexpr std::array<double, 6> kA{-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                                   1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
constexpr std::array<double, 5> kB{-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02, 6.680131188771972e+01,
                                   -1.328068155288572e+01};
constexpr std::array<double, 6> kC{-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                   -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
constexpr std::array<double, 4> kD{7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00, 3.754408661907416e+00};

double tail_quantile(double q) {  // Φ⁻¹(p) for small p, q = √(−2 ln p)
  return (((((kC[0] * q + kC[1]) * q + kC[2]) * q + kC[3]) * q + kC[4]) * q + kC[5]) /
         ((((kD[0] * q + kD[1]) * q + kD[2]) * q + kD[3]) * q + 1.0);
}

// Φ⁻¹(p) for p ≤ ½, to Acklam's 1.2·10⁻⁹, then one Halley step on Φ(x) − p with Φ from erfc, which is
// accurate in the lower tail.
double lower_quantile(double p) {
  constexpr double low = 0.02425;
  double x = 0.0;
  if (p < low) {
    x = tail_quantile(std::sqrt(-2.0 * std::log(p)));
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((kA[0] * r + kA[1]) * r + kA[2]) * r + kA[3]) * r + kA[4]) * r + kA[5]) * q /
        (((((kB[0] * r + kB[1]) * r + kB[2]) * r + kB[3]) * r + kB[4]) * r + 1.0);
  }
  const double e = 0.5 * std::erfc(-x / std::numbers::sqrt2) - p;
  const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

}  // namespace

double hit_rate_minus_false_alarm_rate(const ContingencyTable& t) {
  require_counts(t, 1);
  return static_cast<double>(t.n_hi) / static_cast<double>(t.n_tr) - static_cast<double>(t.n_fa) / static_cast<double>(t.n - t.n_tr);
}

double standard_normal_quantile(double p) {
  require_finite(p, "p");
  if (!(p > 0.0 && p < 1.0)) throw InvalidArgument("p", "must lie strictly inside (0, 1)");
  // Above ½ by symmetry: 1 − p is exact there (Sterbenz), and the lower tail is where erfc is accurate.
  return p > 0.5 ? -lower_quantile(1.0 - p) : lower_quantile(p);
}

double sensitivity_index(const ContingencyTable& t) {
  require_counts(t, 0);
  const double h = (static_cast<double>(t.n_hi) + 0.5) / (static_cast<double>(t.n_tr) + 1.0);
  const double f = (static_cast<double>(t.n_fa) + 0.5) / (static_cast<double>(t.n - t.n_tr) + 1.0);
  return standard_normal_quantile(h) - standard_normal_quantile(f);
}

}  // namespace fovx
