#include "fovx/sensors/beam_model.hpp"

#include <cmath>
#include <numbers>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {
namespace {

void require_valid(const BeamModel& m, double z_exp_m) {
  require_positive(m.z_max_m, "z_max_m");
  require_positive(m.sigma_hit_m, "sigma_hit_m");
  require_positive(m.lambda_short_per_m, "lambda_short_per_m");
  require_non_negative(m.w_hit, "w_hit");
  require_non_negative(m.w_short, "w_short");
  require_non_negative(m.w_max, "w_max");
  require_non_negative(m.w_rand, "w_rand");
  if (std::abs(m.w_hit + m.w_short + m.w_max + m.w_rand - 1.0) > 1e-9) {
    throw InvalidArgument("w_hit", "the weights w_hit + w_short + w_max + w_rand must sum to 1");
  }
  require_positive(z_exp_m, "z_exp_m");
  require_in_range(z_exp_m, 0.0, NamedBound{"z_max_m", m.z_max_m}, "z_exp_m");
}

// Φ(upper) − Φ(lower) for lower ≤ upper, lower < 0 (z_exp > 0). In the lower tail, as a difference of
// erfc values, which keep their precision there; elsewhere as a difference of erf values, which keep
// theirs near 0, where both cdf values approach 1/2 and their difference would cancel (to 0 for σ_hit
// far above z_max: η = 0 and a cdf of 0/0).
double standard_normal_mass_between(double lower, double upper) {
  const double a = lower / std::numbers::sqrt2, b = upper / std::numbers::sqrt2;
  if (b <= -0.5) return 0.5 * (std::erfc(-b) - std::erfc(-a));
  return 0.5 * (std::erf(b) - std::erf(a));
}

// The Gaussian's cumulative mass from 0 to z, and its mass η inside [0, z_max].
double hit_mass_below(const BeamModel& m, double z_exp_m, double z_m) {
  return standard_normal_mass_between(-z_exp_m / m.sigma_hit_m, (z_m - z_exp_m) / m.sigma_hit_m);
}

double short_normaliser(const BeamModel& m, double z_exp_m) { return -std::expm1(-m.lambda_short_per_m * z_exp_m); }

double hit_sample(const BeamModel& m, double z_exp_m, double u) {
  const double target = u * hit_mass_below(m, z_exp_m, m.z_max_m);
  double lo = 0.0, hi = m.z_max_m;
  for (int i = 0; i < 80; ++i) {  // 80 halvings shrink [0, z_max] below one ulp of z_max
    const double mid = 0.5 * (lo + hi);
    (hit_mass_below(m, z_exp_m, mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double beam_model_density(const BeamModel& model, double z_exp_m, double z_m) {
  require_valid(model, z_exp_m);
  require_in_range(z_m, 0.0, NamedBound{"z_max_m", model.z_max_m}, "z_m");
  const double x = (z_m - z_exp_m) / model.sigma_hit_m;
  // σ_hit multiplies η rather than √(2π): for σ_hit near DBL_MAX the density stays ≈ 1/z_max.
  const double hit =
      std::exp(-0.5 * x * x) / std::sqrt(2.0 * std::numbers::pi) / (model.sigma_hit_m * hit_mass_below(model, z_exp_m, model.z_max_m));
  const double lambda = model.lambda_short_per_m;
  const double unexpected = z_m <= z_exp_m ? lambda * std::exp(-lambda * z_m) / short_normaliser(model, z_exp_m) : 0.0;
  return model.w_hit * hit + model.w_short * unexpected + model.w_rand / model.z_max_m;
}

double beam_model_max_range_probability(const BeamModel& model) {
  require_valid(model, model.z_max_m);
  return model.w_max;
}

double beam_model_cdf(const BeamModel& model, double z_exp_m, double z_m) {
  require_valid(model, z_exp_m);
  require_in_range(z_m, 0.0, NamedBound{"z_max_m", model.z_max_m}, "z_m");
  if (z_m == model.z_max_m) return 1.0;
  const double hit = hit_mass_below(model, z_exp_m, z_m) / hit_mass_below(model, z_exp_m, model.z_max_m);
  // Every short reading lies below z_exp; the quotient would be 0/0 where λ·z_exp underflows.
  const double unexpected = z_m >= z_exp_m ? 1.0 : -std::expm1(-model.lambda_short_per_m * z_m) / short_normaliser(model, z_exp_m);
  return model.w_hit * hit + model.w_short * unexpected + model.w_rand * z_m / model.z_max_m;
}

double beam_model_sample(const BeamModel& model, double z_exp_m, Rng& rng) {
  require_valid(model, z_exp_m);
  const double pick = rng.uniform01();
  const double u = rng.uniform01();
  if (pick < model.w_hit) return hit_sample(model, z_exp_m, u);
  if (pick < model.w_hit + model.w_short) {
    return -std::log1p(-u * short_normaliser(model, z_exp_m)) / model.lambda_short_per_m;
  }
  if (pick < model.w_hit + model.w_short + model.w_max) return model.z_max_m;
  return u * model.z_max_m;
}

}  // namespace fovx
