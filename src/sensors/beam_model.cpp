#include "sensors/beam_model.hpp"

#include <cmath>
#include <numbers>

#include "core/invalid_argument.hpp"
#include "core/require.hpp"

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

double standard_normal_cdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

// The Gaussian's cumulative mass from 0 to z, and its mass η inside [0, z_max].
double hit_mass_below(const BeamModel& m, double z_exp_m, double z_m) {
  return standard_normal_cdf((z_m - z_exp_m) / m.sigma_hit_m) - standard_normal_cdf(-z_exp_m / m.sigma_hit_m);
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
  const double gaussian = std::exp(-0.5 * x * x) / (model.sigma_hit_m * std::sqrt(2.0 * std::numbers::pi));
  const double hit = gaussian / hit_mass_below(model, z_exp_m, model.z_max_m);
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
  const double unexpected =
      -std::expm1(-model.lambda_short_per_m * std::min(z_m, z_exp_m)) / short_normaliser(model, z_exp_m);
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
