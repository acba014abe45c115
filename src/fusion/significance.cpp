#include "fovx/fusion/significance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {
namespace {

void require_length(double length_m, const char* argument) {
  require_finite(length_m, argument);
  require_non_negative(length_m, argument);
}

void require_reduction(double eta, double eta_l, const char* argument) {
  require_finite(eta, argument);
  require_in_range(eta, 0.0, NamedBound{"eta_l", eta_l}, argument);
}

}  // namespace

InverseSensorModel approximated_point_model(const InverseSensorModel& laser, double sigma_e_m, double eta_point, double z_max_f_m) {
  require_admissible(laser);
  require_finite(sigma_e_m, "sigma_e_m");
  if (!(sigma_e_m >= laser.sigma_m)) throw InvalidArgument("sigma_e_m", "must be at least the laser's σ_l, its sigma_m (EQ-4.9)");
  // The point's η and Z_max,F by their own names: the laser's model has an eta and a z_max_m as well.
  require_non_negative(eta_point, "eta_point");
  require_positive_or_infinite(z_max_f_m, "z_max_f_m");
  const double eta_max = max_admissible_eta(sigma_e_m, laser.p_unknown);
  if (eta_point > eta_max) {
    throw InvalidArgument("eta_point",
                          "is not admissible (eq. 2.26): it must not exceed (1 - p_unknown)·sigma_e·sqrt(2π) = " + std::to_string(eta_max));
  }
  // Admissible by the checks above (the laser's p's, σ_E ≥ σ_l > 0, η and Z_max,F): no second check
  // per point.
  InverseSensorModel model = laser;
  model.sigma_m = sigma_e_m;
  model.eta = eta_point;
  model.z_max_m = std::min(z_max_f_m, std::numeric_limits<double>::max());
  return model;
}

double eta_by_distance(double eta_l, double kl_m, double kp_m) {
  require_length(eta_l, "eta_l");
  require_length(kl_m, "kl_m");
  require_length(kp_m, "kp_m");
  if (kp_m <= kl_m) return eta_l;
  return eta_l * (kl_m / kp_m);
}

double intercept_size_m(double b_m, double z_a_m, double z_b_m) {
  require_finite(b_m, "b_m");
  require_positive(z_a_m, "z_a_m");
  require_positive(z_b_m, "z_b_m");
  return b_m * z_a_m / z_b_m;
}

double pixels_per_metre(double f_px, double z_m) {
  require_positive(f_px, "f_px");
  require_positive(z_m, "z_m");
  return f_px / z_m;
}

double eta_by_range(double eta_l, double z_m, double z_min_m) {
  require_length(eta_l, "eta_l");
  require_positive(z_min_m, "z_min_m");
  require_positive(z_m, "z_m");
  if (z_m <= z_min_m) return eta_l;
  // n(Z)/n(Z_min) for any focal length: it cancels.
  return eta_l * pixels_per_metre(1.0, z_m) / pixels_per_metre(1.0, z_min_m);
}

double fused_significance(double eta_l, double eta_d, double eta_z, SignificanceCombination combination) {
  require_length(eta_l, "eta_l");
  require_reduction(eta_d, eta_l, "eta_d");
  require_reduction(eta_z, eta_l, "eta_z");
  if (combination == SignificanceCombination::minimum) return std::min(eta_d, eta_z);
  if (eta_l == 0.0) return 0.0;
  // The product is at most either factor; the min keeps rounding from lifting it above them.
  return std::min({eta_d * (eta_z / eta_l), eta_d, eta_z});
}

}  // namespace fovx
