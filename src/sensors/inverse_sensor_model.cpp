#include "fovx/sensors/inverse_sensor_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {
namespace {

const double kSqrtTwoPi = std::sqrt(2.0 * std::numbers::pi);

void require_range_pair(double z_m, double z_p_m, double z_max_m) {
  require_positive(z_max_m, "z_max_m");
  require_in_range(z_m, 0.0, NamedBound{"z_max_m", z_max_m}, "z_m");
  require_non_negative(z_p_m, "z_p_m");
}

void require_hit(double z_p_m, double z_max_m) {
  if (z_p_m > z_max_m) throw InvalidArgument("z_p_m", "lies beyond z_max_m: use inverse_sensor_probability (eq. 2.27)");
}

// Eqs. 2.24 and 2.25 without input checks: each public function checks its inputs once, and
// inverse_sensor_probability, which map integration calls per cell, should not check them three times.
double base_of(const InverseSensorModel& model, double z_m, double z_p_m) { return z_m < z_p_m ? model.p_free : model.p_unknown; }

// Beyond this exponent exp underflows to exactly 0 (below about −745.13); returning 0 there gives the
// same value without libm's slow underflow path, which most cells of a long ray take.
constexpr double kExpUnderflow = 745.2;

double object_of(const InverseSensorModel& model, double z_m, double z_p_m) {
  const double d = (z_m - z_p_m) / model.sigma_m;
  const double exponent = 0.5 * d * d;
  if (exponent > kExpUnderflow) return 0.0;
  return (model.eta / (model.sigma_m * kSqrtTwoPi) + model.p_unknown - base_of(model, z_m, z_p_m)) * std::exp(-exponent);
}

void require_model_and_hit(const InverseSensorModel& model, double z_m, double z_p_m) {
  require_admissible(model);
  require_range_pair(z_m, z_p_m, model.z_max_m);
  require_hit(z_p_m, model.z_max_m);
}

InverseSensorModel with_peak(double peak_probability) {
  InverseSensorModel model;
  model.eta = eta_for_peak_probability(peak_probability, model.sigma_m, model.p_unknown);
  return model;
}

}  // namespace

double ideal_inverse_sensor_probability(double z_m, double z_p_m, double z_max_m) {
  require_range_pair(z_m, z_p_m, z_max_m);
  require_hit(z_p_m, z_max_m);
  if (z_m < z_p_m) return 0.0;
  return z_m == z_p_m ? 1.0 : 0.5;
}

double base_probability(const InverseSensorModel& model, double z_m, double z_p_m) {
  require_model_and_hit(model, z_m, z_p_m);
  return base_of(model, z_m, z_p_m);
}

double object_probability(const InverseSensorModel& model, double z_m, double z_p_m) {
  require_model_and_hit(model, z_m, z_p_m);
  return object_of(model, z_m, z_p_m);
}

std::optional<double> inverse_sensor_probability(const InverseSensorModel& model, double z_m, double z_p_m) {
  require_admissible(model);
  require_range_pair(z_m, z_p_m, model.z_max_m);
  if (z_p_m > model.z_max_m) {
    if (z_m < model.z_max_m) return model.p_free;
    return std::nullopt;
  }
  return hit_probability_checked_by_caller(model, z_m, z_p_m);
}

double hit_probability_checked_by_caller(const InverseSensorModel& model, double z_m, double z_p_m) {
  // EQ-2.26 keeps the exact value in [0, 1]; the clamp only removes rounding at the admissible limit.
  return std::clamp(base_of(model, z_m, z_p_m) + object_of(model, z_m, z_p_m), 0.0, 1.0);
}

double peak_probability(const InverseSensorModel& model) {
  require_admissible(model);
  return model.p_unknown + model.eta / (model.sigma_m * kSqrtTwoPi);
}

double max_admissible_eta(double sigma_m, double p_unknown) {
  require_positive(sigma_m, "sigma_m");
  require_in_open_range(p_unknown, 0.0, 1.0, "p_unknown");
  return (1.0 - p_unknown) * sigma_m * kSqrtTwoPi;
}

double eta_for_peak_probability(double peak_probability, double sigma_m, double p_unknown) {
  require_positive(sigma_m, "sigma_m");
  require_in_open_range(p_unknown, 0.0, 1.0, "p_unknown");
  require_in_range(peak_probability, NamedBound{"p_unknown", p_unknown}, 1.0, "peak_probability");
  return (peak_probability - p_unknown) * sigma_m * kSqrtTwoPi;
}

void require_admissible(const InverseSensorModel& model) {
  require_in_open_range(model.p_unknown, 0.0, 1.0, "p_unknown");
  require_in_range(model.p_free, 0.0, NamedBound{"p_unknown", model.p_unknown}, "p_free");
  if (model.p_free == 0.0 || model.p_free == model.p_unknown) {
    throw InvalidArgument("p_free", "must lie strictly between 0 and p_unknown");
  }
  require_positive(model.sigma_m, "sigma_m");
  require_positive(model.z_max_m, "z_max_m");
  const double eta_max = max_admissible_eta(model.sigma_m, model.p_unknown);
  require_finite(model.eta, "eta");
  if (model.eta < 0.0 || model.eta > eta_max) {
    throw InvalidArgument("eta", "is not admissible (eq. 2.26): it must lie in [0, (1 - p_unknown)·sigma·sqrt(2π)] = [0, " +
                                     std::to_string(eta_max) + "] for sigma_m = " + std::to_string(model.sigma_m));
  }
}

namespace inverse_model_presets {

InverseSensorModel laser_hit_p08() { return with_peak(0.8); }
InverseSensorModel laser_admissible_limit() { return with_peak(1.0); }
InverseSensorModel laser_weak_hit_p06() { return with_peak(0.6); }

}  // namespace inverse_model_presets

}  // namespace fovx
