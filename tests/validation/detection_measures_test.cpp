// spec: EQ-4.16, ALG-sensitivity-index, ERR-4.12
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <cmath>

#include "fovx/validation/detection_measures.hpp"

using namespace fovx;

TEST_CASE("eq. 4.16 by hand, and with the print's n false alarms do not count", "[EQ-4.16][ERR-4.12][analytic]") {
  CHECK(hit_rate_minus_false_alarm_rate({90, 10, 100, 1100}) == Approx(0.9 - 0.01).epsilon(1e-15));
  CHECK(hit_rate_minus_false_alarm_rate({100, 0, 100, 1000}) == 1.0);
  CHECK(hit_rate_minus_false_alarm_rate({0, 900, 100, 1000}) == -1.0);
  // n = 8^12 leaves: 8716 false alarms (our OT_T's size) move the value by 1.3·10⁻⁷ only.
  const long long n = 68719476736LL;
  CHECK(hit_rate_minus_false_alarm_rate({4831, 0, 4831, n}) - hit_rate_minus_false_alarm_rate({4831, 8716, 4831, n}) ==
        Approx(8716.0 / (n - 4831)).epsilon(1e-8));  // a difference of two numbers near 1
  CHECK_THROWS_WITH(hit_rate_minus_false_alarm_rate({0, 0, 0, 10}), Catch::Contains("n_tr"));
  CHECK_THROWS_WITH(hit_rate_minus_false_alarm_rate({11, 0, 10, 20}), Catch::Contains("n_hi"));
  CHECK_THROWS_WITH(hit_rate_minus_false_alarm_rate({1, 11, 10, 20}), Catch::Contains("n_fa"));
  CHECK_THROWS_WITH(hit_rate_minus_false_alarm_rate({1, 0, 10, 10}), Catch::Contains("'n'"));
}

TEST_CASE("eq. 4.16 lies in [−1, 1], rises with hits and falls with false alarms", "[EQ-4.16][property]") {
  rc::prop("random tables", [] {
    const long long n_tr = *rc::gen::inRange(1, 1000), rest = *rc::gen::inRange(1, 100000);
    const long long n_hi = *rc::gen::inRange(0LL, n_tr + 1), n_fa = *rc::gen::inRange(0LL, rest + 1);
    const ContingencyTable t{n_hi, n_fa, n_tr, n_tr + rest};
    const double v = hit_rate_minus_false_alarm_rate(t);
    RC_ASSERT(v >= -1.0);
    RC_ASSERT(v <= 1.0);
    if (n_hi < n_tr) RC_ASSERT(hit_rate_minus_false_alarm_rate({n_hi + 1, n_fa, n_tr, n_tr + rest}) > v);
    if (n_fa < rest) RC_ASSERT(hit_rate_minus_false_alarm_rate({n_hi, n_fa + 1, n_tr, n_tr + rest}) < v);
  });
}

TEST_CASE("the normal quantile and d′ by hand", "[ALG-sensitivity-index][analytic]") {
  CHECK(standard_normal_quantile(0.5) == 0.0);
  CHECK(standard_normal_quantile(0.975) == Approx(1.959963984540054).epsilon(1e-15));
  CHECK(standard_normal_quantile(0.8413447460685429) == Approx(1.0).epsilon(1e-15));  // Φ(1)
  CHECK(standard_normal_quantile(1e-10) == Approx(-6.361340902404056).epsilon(1e-14));
  // H = (19 + ½)/20 = 0.975 and F = (0 + ½)/20 = 0.025: d′ = 2·1.959963984540054.
  CHECK(sensitivity_index({19, 0, 19, 38}) == Approx(3.919927969080108).epsilon(1e-14));
  CHECK(sensitivity_index({0, 0, 0, 10}) == Approx(standard_normal_quantile(0.5) - standard_normal_quantile(0.5 / 11)).epsilon(1e-15));
  CHECK_THROWS_WITH(standard_normal_quantile(1.0), Catch::Contains("'p'"));
  CHECK_THROWS_WITH(standard_normal_quantile(NAN), Catch::Contains("'p'"));
}

TEST_CASE("Φ(Φ⁻¹(p)) = p, and d′ is zero when hits and false alarms come at one rate", "[ALG-sensitivity-index][property]") {
  rc::prop("random probabilities across both tails, random tables", [] {
    const double p = std::pow(10.0, -*rc::gen::inRange(0, 300) / 20.0) * *rc::gen::inRange(1, 1000) / 1000.0;
    RC_PRE(p > 0.0 && p < 1.0);
    const double x = standard_normal_quantile(p);
    // The tail beyond |x| is min(p, 1 − p) (exact for p ≥ ½). x itself is rounded: the tail then moves by
    // about |x|·ulp(x) of itself, so the bound grows with x².
    const double tail = std::min(p, 1.0 - p);
    RC_ASSERT(std::abs(0.5 * std::erfc(std::abs(x) / std::sqrt(2.0)) - tail) <= 1e-15 * (1.0 + x * x) * tail);
    RC_ASSERT((x < 0.0) == (p < 0.5));
    const double q = 1.0 - p;  // and 1 − q is exact: the quantile is odd about ½
    RC_ASSERT(standard_normal_quantile(q) == -standard_normal_quantile(1.0 - q));
    const long long k = *rc::gen::inRange(1, 500);
    RC_ASSERT(std::abs(sensitivity_index({k, k, 2 * k, 4 * k})) < 1e-12);  // H = F = ½
  });
}
