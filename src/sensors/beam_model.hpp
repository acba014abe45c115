#pragma once
// spec: ALG-beam-model (spec/2.3-sensors.md) — the forward (physical) beam model after Fox et al.:
// measurement noise, unexpected obstacles, random readings and readings at maximum range.

#include "fovx/core/random.hpp"

namespace fovx {

/// The four components and their parameters. The weights are ≥ 0 and sum to 1.
struct BeamModel {
  double z_max_m = 30.0;            ///< maximum range, > 0
  double sigma_hit_m = 0.03;        ///< standard deviation of the noise around the expected range, > 0
  double lambda_short_per_m = 0.5;  ///< rate of the exponential for unexpected obstacles, > 0
  double w_hit = 0.85;
  double w_short = 0.05;
  double w_max = 0.05;
  double w_rand = 0.05;
};

/// Density of the continuous part at range z ∈ [0, z_max] for the expected range z_exp ∈ (0, z_max]:
/// w_hit·N(z; z_exp, σ)/η + w_short·λe^(−λz)/(1 − e^(−λ z_exp))·[z ≤ z_exp] + w_rand/z_max, with η the
/// mass of the Gaussian inside [0, z_max]. The point mass w_max at z_max is beam_model_max_range_probability.
/// spec: ALG-beam-model
double beam_model_density(const BeamModel& model, double z_exp_m, double z_m);

/// The probability of a reading at exactly z_max (no echo or out of range): w_max.
/// spec: ALG-beam-model
double beam_model_max_range_probability(const BeamModel& model);

/// P(Z ≤ z) including the point mass at z_max: 1 at z = z_max.
/// spec: ALG-beam-model
double beam_model_cdf(const BeamModel& model, double z_exp_m, double z_m);

/// One reading drawn from the model: a component by its weight, then inverse-transform sampling
/// (bisection for the truncated Gaussian), so the sequence depends only on the seed.
/// spec: ALG-beam-model
double beam_model_sample(const BeamModel& model, double z_exp_m, Rng& rng);

}  // namespace fovx
