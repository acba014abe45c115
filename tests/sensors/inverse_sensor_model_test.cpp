// spec: EQ-2.22 … EQ-2.27, ERR-2.15
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "fovx/sensors/inverse_sensor_model.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;
using fovx::test::kPi;
using fovx::test::rejected_argument;
using fovx::test::rejection_message;
using fovx::test::uniform;

namespace {

const double kSqrtTwoPi = std::sqrt(2 * kPi);

// Every admissible model: p_free in (0, p_unknown), σ > 0, 0 <= η <= η_max.
rc::Gen<InverseSensorModel> any_admissible_model() {
  return rc::gen::apply(
      [](double p_unknown, double free_fraction, double sigma, double eta_fraction, double z_max) {
        InverseSensorModel m{free_fraction * p_unknown, p_unknown, sigma, 0.0, z_max};
        m.eta = eta_fraction * max_admissible_eta(sigma, p_unknown);
        return m;
      },
      uniform(0.2, 0.8), uniform(0.01, 0.99), uniform(0.005, 1.0), uniform(0, 1), uniform(5, 80));
}

double p(const InverseSensorModel& m, double z, double z_p) { return *inverse_sensor_probability(m, z, z_p); }

}  // namespace

TEST_CASE("ideal inverse sensor model by hand", "[EQ-2.22][analytic]") {
  CHECK(ideal_inverse_sensor_probability(0.0, 10.0, 30.0) == 0.0);
  CHECK(ideal_inverse_sensor_probability(9.999, 10.0, 30.0) == 0.0);
  CHECK(ideal_inverse_sensor_probability(10.0, 10.0, 30.0) == 1.0);
  CHECK(ideal_inverse_sensor_probability(30.0, 10.0, 30.0) == 0.5);
  CHECK(rejected_argument([] { ideal_inverse_sensor_probability(31.0, 10.0, 30.0); }) == "z_m");
  CHECK(rejected_argument([] { ideal_inverse_sensor_probability(1.0, 40.0, 30.0); }) == "z_p_m");
}

TEST_CASE("the ideal model is a step: free, hit, unknown", "[EQ-2.22][property]") {
  rc::prop("p = 0 before Z_p, 1 at Z_p, 0.5 behind", [] {
    const double z_max = *uniform(1, 60), z_p = *uniform(0, 1) * z_max, z = *uniform(0, 1) * z_max;
    const double expected = z < z_p ? 0.0 : (z == z_p ? 1.0 : 0.5);
    RC_ASSERT(ideal_inverse_sensor_probability(z, z_p, z_max) == expected);
  });
}

TEST_CASE("realistic inverse sensor model by hand", "[EQ-2.23][EQ-2.24][EQ-2.25][analytic]") {
  const InverseSensorModel m{0.3, 0.5, 0.1, 0.3 * 0.1 * kSqrtTwoPi, 30.0};  // peak 0.8
  CHECK(base_probability(m, 4.0, 5.0) == 0.3);
  CHECK(base_probability(m, 5.0, 5.0) == 0.5);
  CHECK(p(m, 5.0, 5.0) == Approx(0.8).epsilon(1e-14));
  // One σ behind the hit: 0.5 + 0.3·e^(−1/2); one σ before it: 0.3 + (0.3 + 0.5 − 0.3)·e^(−1/2).
  CHECK(p(m, 5.1, 5.0) == Approx(0.5 + 0.3 * std::exp(-0.5)).epsilon(1e-13));
  CHECK(p(m, 4.9, 5.0) == Approx(0.3 + 0.5 * std::exp(-0.5)).epsilon(1e-13));
  CHECK(object_probability(m, 4.9, 5.0) == Approx(0.5 * std::exp(-0.5)).epsilon(1e-13));
  CHECK(p(m, 0.0, 5.0) == Approx(0.3).margin(1e-12));
}

TEST_CASE("the realistic model stays a probability, peaks at the hit and relaxes to the base", "[EQ-2.23][EQ-2.24][EQ-2.25][property]") {
  rc::prop("0 <= p <= 1; max at Z_p equal to p_unknown + η/(σ√(2π)); p -> p_base at 8σ", [] {
    const InverseSensorModel m = *any_admissible_model();
    const double z_p = *uniform(0, 1) * m.z_max_m, z = *uniform(0, 1) * m.z_max_m;
    const double value = p(m, z, z_p), peak = m.p_unknown + m.eta / (m.sigma_m * kSqrtTwoPi);
    RC_ASSERT(value >= 0.0);
    RC_ASSERT(value <= 1.0);
    RC_ASSERT(value <= peak + 1e-15);
    RC_ASSERT(std::abs(p(m, z_p, z_p) - peak) < 1e-14);
    if (std::abs(z - z_p) > 8 * m.sigma_m) {
      RC_ASSERT(std::abs(value - base_probability(m, z, z_p)) < 1e-13);
    }
  });
}

TEST_CASE("the realistic model is continuous at the hit and its bump has the same shape on both sides", "[EQ-2.23][property]") {
  rc::prop("p(Z_p ± 0) = p(Z_p); (p(Z_p−d)−p_free)/(p(Z_p)−p_free) = (p(Z_p+d)−p_unknown)/(p(Z_p)−p_unknown)", [] {
    InverseSensorModel m = *any_admissible_model();
    m.eta = std::max(m.eta, 1e-3 * max_admissible_eta(m.sigma_m, m.p_unknown));
    const double z_p = *uniform(0.3, 0.7) * m.z_max_m, d = *uniform(0, 3) * m.sigma_m;
    const double peak = p(m, z_p, z_p);
    RC_ASSERT(std::abs(p(m, std::nextafter(z_p, 0.0), z_p) - peak) < 1e-12);
    const double before = (p(m, z_p - d, z_p) - m.p_free) / (peak - m.p_free);
    const double behind = (p(m, z_p + d, z_p) - m.p_unknown) / (peak - m.p_unknown);
    RC_ASSERT(std::abs(before - behind) < 1e-9);
  });
}

TEST_CASE("admissible significance by hand and rejection of an inadmissible one", "[EQ-2.26][ERR-2.15][analytic]") {
  // η_max = (1 − 0.5)·0.03·√(2π) = 0.0375994…; the 0.8 hit needs 0.3·0.03·√(2π).
  CHECK(max_admissible_eta(0.03, 0.5) == Approx(0.5 * 0.03 * kSqrtTwoPi).epsilon(1e-15));
  CHECK(eta_for_peak_probability(0.8, 0.03, 0.5) == Approx(0.3 * 0.03 * kSqrtTwoPi).epsilon(1e-14));
  InverseSensorModel m;
  m.eta = 1.01 * max_admissible_eta(m.sigma_m, m.p_unknown);
  CHECK(rejected_argument([&] { require_admissible(m); }) == "eta");
  m.eta = -1e-6;  // eq. 2.26 alone would allow it; a hit must not be evidence of free space (ERR-2.15)
  CHECK(rejected_argument([&] { require_admissible(m); }) == "eta");
  m.eta = 0.0;
  m.sigma_m = 0.0;
  CHECK(rejected_argument([&] { require_admissible(m); }) == "sigma_m");
  m.sigma_m = 0.03;
  m.p_free = 0.5;
  CHECK(rejected_argument([&] { require_admissible(m); }) == "p_free");
  CHECK_NOTHROW(require_admissible(inverse_model_presets::laser_admissible_limit()));
  // p_unknown lies in (0, 1), ends excluded, for the bound as for the model.
  for (const double p_unknown : {0.0, 1.0}) {
    CHECK(rejected_argument([&] { max_admissible_eta(0.03, p_unknown); }) == "p_unknown");
    CHECK(rejected_argument([&] { eta_for_peak_probability(1.0, 0.03, p_unknown); }) == "p_unknown");
  }
}

TEST_CASE("a peak below p_unknown is rejected naming p_unknown as the bound it falls below", "[EQ-2.26][bad-input]") {
  // The peak's interval [p_unknown, 1] starts at another input: raising p_unknown above a valid peak
  // must point at p_unknown too, not only at the peak that was given.
  CHECK(rejected_argument([] { eta_for_peak_probability(0.8, 0.03, 0.9); }) == "peak_probability");
  CHECK_THAT(rejection_message([] { eta_for_peak_probability(0.8, 0.03, 0.9); }),
             Catch::Matchers::Contains("[p_unknown, 1] = [0.90000000000000002, 1]"));
  CHECK(eta_for_peak_probability(0.9, 0.03, 0.9) == 0.0);
}

TEST_CASE("the admissible bound is tight: η_max reaches p = 1 at the hit, and more is refused", "[EQ-2.26][property]") {
  // The model itself is evaluated at the bound, and the check is asked beyond it (the earlier version
  // only repeated the bound's formula with 1.001 in it).
  rc::prop("η = η_max gives p(Z_p) = 1 within rounding; η = 1.001·η_max is rejected naming eta", [] {
    const double sigma = *uniform(0.005, 1), p_unknown = *uniform(0.2, 0.8);
    InverseSensorModel m{0.5 * p_unknown, p_unknown, sigma, max_admissible_eta(sigma, p_unknown), 30.0};
    RC_ASSERT(p(m, 15.0, 15.0) <= 1.0);
    RC_ASSERT(p(m, 15.0, 15.0) >= 1.0 - 1e-12);
    m.eta *= 1.001;
    RC_ASSERT(rejected_argument([&] { require_admissible(m); }) == "eta");
  });
}

TEST_CASE("a reading beyond the maximum range marks the beam free up to Z_max and nothing after", "[EQ-2.27][analytic]") {
  const InverseSensorModel m = inverse_model_presets::laser_hit_p08();
  CHECK(inverse_sensor_probability(m, 10.0, 31.0) == std::optional<double>(m.p_free));
  CHECK_FALSE(inverse_sensor_probability(m, 30.0, 31.0).has_value());
  CHECK(rejected_argument([&] { inverse_sensor_probability(m, 30.5, 31.0); }) == "z_m");
}

TEST_CASE("beyond the maximum range the model is flat and free", "[EQ-2.27][property]") {
  rc::prop("Z_p > Z_max: p(Z) = p_free for every Z < Z_max", [] {
    const InverseSensorModel m = *any_admissible_model();
    const double z = *uniform(0, 0.999999) * m.z_max_m, z_p = m.z_max_m * (1 + *uniform(1e-9, 2));
    RC_ASSERT(inverse_sensor_probability(m, z, z_p) == std::optional<double>(m.p_free));
  });
}

TEST_CASE("the named parameter sets put the peak where their names say", "[EQ-2.26][ERR-2.15][analytic]") {
  using namespace inverse_model_presets;
  CHECK(p(laser_hit_p08(), 12.0, 12.0) == Approx(0.8).epsilon(1e-14));
  CHECK(p(laser_weak_hit_p06(), 12.0, 12.0) == Approx(0.6).epsilon(1e-14));
  CHECK(p(laser_admissible_limit(), 12.0, 12.0) == 1.0);
  CHECK(peak_probability(laser_hit_p08()) == Approx(0.8).epsilon(1e-14));
  CHECK(laser_hit_p08().eta == Approx(0.3 * 0.03 * kSqrtTwoPi).epsilon(1e-14));
}

TEST_CASE("the per-cell path of a ray gives the checked model's value bit for bit, far tails included", "[EQ-2.23][EQ-2.25][property]") {
  rc::prop("hit_probability_checked_by_caller == inverse_sensor_probability; the object term == its formula with std::exp", [] {
    const InverseSensorModel m = *any_admissible_model();
    const double z_p = *uniform(0, 1) * m.z_max_m, z = *uniform(0, 1) * m.z_max_m;
    RC_ASSERT(hit_probability_checked_by_caller(m, z, z_p) == p(m, z, z_p));
    const double d = (z - z_p) / m.sigma_m;
    const double base = z < z_p ? m.p_free : m.p_unknown;
    const double printed = (m.eta / (m.sigma_m * kSqrtTwoPi) + m.p_unknown - base) * std::exp(-0.5 * d * d);
    RC_ASSERT(object_probability(m, z, z_p) == printed);
  });
}

TEST_CASE("a bound that is another input is named beside its value", "[EQ-2.25][bad-input]") {
  InverseSensorModel model = inverse_model_presets::laser_hit_p08();
  model.p_unknown = 5e-324;  // the smallest subnormal: the default p_free = 0.4 lies above it
  const std::string message = test::rejection_message([&] { require_admissible(model); });
  // Before: "must lie in [0, 4.9406564584124654e-324]", which does not say that p_unknown is the bound.
  CHECK_THAT(message, Catch::StartsWith("argument 'p_free'") && Catch::Contains("p_unknown"));
}
