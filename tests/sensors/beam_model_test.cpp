// spec: ALG-beam-model
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <vector>

#include "fovx/sensors/beam_model.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;
using fovx::test::rejected_argument;
using fovx::test::uniform;

namespace fovx {

// How rapidcheck prints a counterexample.
inline void showValue(const BeamModel& m, std::ostream& os) {
  os << "z_max " << m.z_max_m << " sigma " << m.sigma_hit_m << " lambda " << m.lambda_short_per_m << " weights " << m.w_hit << " "
     << m.w_short << " " << m.w_max << " " << m.w_rand;
}

}  // namespace fovx

namespace {

rc::Gen<BeamModel> any_beam_model() {
  return rc::gen::apply(
      [](double z_max, double sigma, double lambda, double a, double b, double c, double d) {
        const double sum = a + b + c + d;
        return BeamModel{z_max, sigma, lambda, a / sum, b / sum, c / sum, d / sum};
      },
      uniform(5, 60), uniform(0.01, 1.0), uniform(0.05, 2.0), uniform(0.05, 1), uniform(0, 1), uniform(0, 1), uniform(0, 1));
}

// ∫ density over [a, b] by composite Simpson with 20000 panels.
double integral_of_density(const BeamModel& m, double z_exp, double a, double b) {
  const int n = 20000;
  const double h = (b - a) / n;
  double sum = beam_model_density(m, z_exp, a) + beam_model_density(m, z_exp, b);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * beam_model_density(m, z_exp, a + i * h);
  return sum * h / 3;
}

}  // namespace

TEST_CASE("beam model density and distribution by hand", "[ALG-beam-model][analytic]") {
  // Only the uniform component: density 1/z_max, CDF linear.
  const BeamModel uniform_only{20.0, 0.1, 1.0, 0.0, 0.0, 0.0, 1.0};
  CHECK(beam_model_density(uniform_only, 10.0, 3.0) == Approx(0.05).epsilon(1e-15));
  CHECK(beam_model_cdf(uniform_only, 10.0, 5.0) == Approx(0.25).epsilon(1e-15));
  // Only the point mass at z_max: the CDF is 0 below z_max and 1 at it.
  const BeamModel max_only{20.0, 0.1, 1.0, 0.0, 0.0, 1.0, 0.0};
  CHECK(beam_model_cdf(max_only, 10.0, 19.999) == 0.0);
  CHECK(beam_model_cdf(max_only, 10.0, 20.0) == 1.0);
  CHECK(beam_model_max_range_probability(max_only) == 1.0);
  // Only the Gaussian, far from the borders: the peak is 1/(σ√(2π)); half the mass lies below z_exp.
  const BeamModel hit_only{30.0, 0.5, 1.0, 1.0, 0.0, 0.0, 0.0};
  CHECK(beam_model_density(hit_only, 15.0, 15.0) == Approx(1 / (0.5 * std::sqrt(2 * fovx::test::kPi))).epsilon(1e-12));
  CHECK(beam_model_cdf(hit_only, 15.0, 15.0) == Approx(0.5).epsilon(1e-12));
  // Only the exponential with λ = 1 and z_exp = ln 4: CDF(ln 2) = (1 − 1/2)/(1 − 1/4) = 2/3.
  const BeamModel short_only{30.0, 0.5, 1.0, 0.0, 1.0, 0.0, 0.0};
  CHECK(beam_model_cdf(short_only, std::log(4.0), std::log(2.0)) == Approx((1 - 0.5) / (1 - 0.25)).epsilon(1e-14));
  CHECK(beam_model_density(short_only, 2.0, 2.5) == 0.0);
}

TEST_CASE("beam model rejects inconsistent parameters by name", "[ALG-beam-model][analytic]") {
  CHECK(rejected_argument([] { beam_model_density({30, 0.1, 1, 0.5, 0.5, 0.5, 0}, 10, 5); }) == "w_hit");
  CHECK(rejected_argument([] { beam_model_density({30, 0.0, 1, 1, 0, 0, 0}, 10, 5); }) == "sigma_hit_m");
  CHECK(rejected_argument([] { beam_model_density({30, 0.1, 1, 1, 0, 0, 0}, 31, 5); }) == "z_exp_m");
  CHECK(rejected_argument([] { beam_model_density({30, 0.1, 1, 1, 0, 0, 0}, 10, -1); }) == "z_m");
  CHECK(rejected_argument([] { beam_model_cdf({-1, 0.1, 1, 1, 0, 0, 0}, 10, 5); }) == "z_max_m");
}

TEST_CASE("beam model with a Gaussian flatter than the range, or an expected range of 5e-324, by hand", "[ALG-beam-model][bad-input]") {
  // σ_hit = 1e308 over z_max = 30: the Gaussian is uniform to within (30/σ)², so its part of the density
  // is 1/30 and of the cdf z/30. λ = 0.1, z_exp = 12: the short part is λe^(−λz)/(1 − e^(−λ·z_exp)) and
  // (1 − e^(−λz))/(1 − e^(−λ·z_exp)) below z_exp. Both the cdf and the density were 0/0 (η cancelled to 0).
  const BeamModel flat{30.0, 1e308, 0.1, 0.7, 0.1, 0.1, 0.1};
  const double short_mass = 1 - std::exp(-1.2);
  CHECK(beam_model_cdf(flat, 12.0, 10.0) == Approx(0.7 * 10 / 30 + 0.1 * (1 - std::exp(-1.0)) / short_mass + 0.1 * 10 / 30).epsilon(1e-13));
  CHECK(beam_model_density(flat, 12.0, 10.0) == Approx(0.7 / 30 + 0.1 * 0.1 * std::exp(-1.0) / short_mass + 0.1 / 30).epsilon(1e-13));
  // z_exp = 5e-324 with λ = 0.1: λ·z_exp underflows, but every short reading lies below z_exp, so at
  // z = 3 the short part of the cdf is 1 (it was 0/0); the Gaussian (σ 0.2) holds all but 1e-50 of its
  // mass inside [0, 3]: cdf = 0.7 + 0.1 + 0.1·3/30.
  const BeamModel sharp{30.0, 0.2, 0.1, 0.7, 0.1, 0.1, 0.1};
  CHECK(beam_model_cdf(sharp, 5e-324, 3.0) == Approx(0.81).epsilon(1e-14));
}

TEST_CASE("beam model density integrates to one with the point mass", "[ALG-beam-model][property]") {
  rc::prop("∫_0^zmax p(z) dz + w_max = 1 and CDF(z_exp) = ∫_0^z_exp p(z) dz, within 1e-6 (Simpson)", [] {
    const BeamModel m = *any_beam_model();
    const double z_exp = *uniform(0.05, 1.0) * m.z_max_m;
    // The exponential component stops at z_exp, so each integral ends or starts there.
    const double below = integral_of_density(m, z_exp, 0.0, z_exp);
    const double above = integral_of_density(m, z_exp, std::nextafter(z_exp, m.z_max_m), m.z_max_m);
    RC_ASSERT(std::abs(below + above + beam_model_max_range_probability(m) - 1.0) < 1e-6);
    RC_ASSERT(std::abs(beam_model_cdf(m, z_exp, z_exp) - below) < 1e-6);
  });
}

TEST_CASE("beam model samples follow the distribution (chi-square, 30 bins)", "[ALG-beam-model][property]") {
  // 20000 samples in 29 equal bins below z_max plus the bin {z_max}. With 29 degrees of freedom the
  // statistic exceeds 80.44 with probability 1e-6 (scipy.stats.chi2.ppf(1 - 1e-6, 29)), so across the 100
  // parameter sets of one run a correct sampler fails with probability below 1e-4.
  rc::prop("chi-square statistic below the 1e-6 quantile", [] {
    const BeamModel m = *any_beam_model();
    const double z_exp = *uniform(0.05, 1.0) * m.z_max_m;
    Rng rng(*rc::gen::inRange<std::uint64_t>(1, 1u << 30));
    const int n = 20000, bins = 29;
    std::vector<int> counts(static_cast<std::size_t>(bins + 1), 0);
    for (int i = 0; i < n; ++i) {
      const double z = beam_model_sample(m, z_exp, rng);
      RC_ASSERT(z >= 0.0);
      RC_ASSERT(z <= m.z_max_m);
      counts[static_cast<std::size_t>(z == m.z_max_m ? bins : std::min(bins - 1, static_cast<int>(z / m.z_max_m * bins)))]++;
    }
    double chi2 = 0.0;
    int used = 0;
    for (int b = 0; b <= bins; ++b) {
      const double lo = m.z_max_m * b / bins, hi = b + 1 == bins ? m.z_max_m : m.z_max_m * (b + 1) / bins;
      const double p = b == bins ? m.w_max : beam_model_cdf(m, z_exp, std::nextafter(hi, 0.0)) - beam_model_cdf(m, z_exp, lo);
      if (n * p < 5) continue;  // sparse bins are left out, which only lowers the degrees of freedom
      const int count = counts[static_cast<std::size_t>(b)];
      chi2 += (count - n * p) * (count - n * p) / (n * p);
      ++used;
    }
    RC_ASSERT(used >= 1);
    RC_ASSERT(chi2 < 80.44);
  });
}

TEST_CASE("beam model sampling is reproducible from its seed", "[ALG-beam-model][analytic]") {
  const BeamModel m;
  Rng a(42), b(42);
  for (int i = 0; i < 1000; ++i) CHECK(beam_model_sample(m, 12.0, a) == beam_model_sample(m, 12.0, b));
}
