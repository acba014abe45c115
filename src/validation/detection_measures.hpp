#pragma once
// spec: EQ-4.16, ALG-sensitivity-index (spec/4.6-validation.md) — §4.6.2: the two measures of detection
// made from a contingency table: the print's eq. 4.16 and signal detection's sensitivity index.

#include "fovx/validation/contingency_table.hpp"

namespace fovx {

/// Eq. 4.16, n_Hi/n_Tr − n_Fa/(n − n_Tr): the hit rate minus the false-alarm rate, which the print calls
/// d′ (ERR-4.12). Needs 1 ≤ n_tr < n, 0 ≤ n_hi ≤ n_tr, 0 ≤ n_fa ≤ n − n_tr (an InvalidArgument naming the
/// count otherwise).
/// spec: EQ-4.16
double hit_rate_minus_false_alarm_rate(const ContingencyTable& table);

/// Φ⁻¹(p) of the standard normal distribution, p ∈ (0, 1): Acklam's rational approximation refined by
/// one Halley step on erfc, for p > ½ as −Φ⁻¹(1 − p); relative error near 10⁻¹⁵.
/// spec: ALG-sensitivity-index
double standard_normal_quantile(double p);

/// Signal detection's d′ = Φ⁻¹(H) − Φ⁻¹(F) with H = (n_hi + ½)/(n_tr + 1) and F = (n_fa + ½)/(n − n_tr + 1)
/// (the log-linear correction, Hautus 1995). The counts as for eq. 4.16, n_tr = 0 allowed.
/// spec: ALG-sensitivity-index
double sensitivity_index(const ContingencyTable& table);

}  // namespace fovx
