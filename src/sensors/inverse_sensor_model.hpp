#pragma once
// spec: EQ-2.22 … EQ-2.27 (spec/2.3-sensors.md) — occupancy probability along one laser beam.

#include <optional>

namespace fovx {

/// Parameters of the realistic inverse laser model (eqs. 2.23–2.25).
struct InverseSensorModel {
  double p_free = 0.4;     ///< occupancy before the hit, 0 < p_free < p_unknown
  double p_unknown = 0.5;  ///< occupancy where nothing is known, in (0, 1); the thesis fixes 0.5
  double sigma_m = 0.03;   ///< σ_l, range noise of the laser, > 0
  double eta = 0.0;        ///< η_l, significance of the hit, 0 ≤ η_l ≤ max_admissible_eta (EQ-2.26)
  double z_max_m = 30.0;   ///< Z_max, maximum range, > 0
};

/// Eq. 2.22: 0 before the hit, 1 at Z = Z_p exactly, 0.5 behind it up to Z_max.
/// spec: EQ-2.22
double ideal_inverse_sensor_probability(double z_m, double z_p_m, double z_max_m);

/// Eq. 2.24: p_free for 0 ≤ Z < Z_p, p_unknown for Z_p ≤ Z ≤ Z_max.
/// spec: EQ-2.24
double base_probability(const InverseSensorModel& model, double z_m, double z_p_m);

/// Eq. 2.25: (η_l/(σ_l√(2π)) + p_unknown − p_base)·exp(−(Z − Z_p)²/(2σ_l²)).
/// spec: EQ-2.25
double object_probability(const InverseSensorModel& model, double z_m, double z_p_m);

/// Eqs. 2.23 and 2.27: p_base + p_obj for a hit (Z_p ≤ Z_max) at 0 ≤ Z ≤ Z_max; for a reading beyond the
/// range (Z_p > Z_max) p_free for Z < Z_max and no value (nullopt) for Z ≥ Z_max.
/// spec: EQ-2.23, EQ-2.27
std::optional<double> inverse_sensor_probability(const InverseSensorModel& model, double z_m, double z_p_m);

/// inverse_sensor_probability of a hit without its checks, for a caller that evaluates one model along a
/// whole ray and has checked the model (require_admissible) and 0 ≤ z_m ≤ Z_max, 0 ≤ z_p_m ≤ Z_max once.
/// spec: EQ-2.23
double hit_probability_checked_by_caller(const InverseSensorModel& model, double z_m, double z_p_m);

/// p(Z_p, Z_p) = p_unknown + η_l/(σ_l√(2π)), the model's maximum.
/// spec: EQ-2.23
double peak_probability(const InverseSensorModel& model);

/// Eq. 2.26 solved for η_l: the model stays in [0, 1] exactly when 0 ≤ η_l ≤ (1 − p_unknown)·σ_l·√(2π).
/// spec: EQ-2.26
double max_admissible_eta(double sigma_m, double p_unknown);

/// The η_l that puts the peak p(Z_p, Z_p) = p_unknown + η_l/(σ_l√(2π)) at peak_probability.
/// spec: EQ-2.26
double eta_for_peak_probability(double peak_probability, double sigma_m, double p_unknown);

/// Throws InvalidArgument naming the first parameter outside its domain (η_l beyond EQ-2.26 included).
/// spec: EQ-2.26
void require_admissible(const InverseSensorModel& model);

/// Named parameter sets (spec/2.3-sensors.md, "Named inverse-model parameter sets").
namespace inverse_model_presets {
/// Laser hits integrated with p = 0.8 at the endpoint, as the thesis does (§3.2.5).
InverseSensorModel laser_hit_p08();
/// The largest admissible significance: p = 1 at the endpoint.
InverseSensorModel laser_admissible_limit();
/// A weak hit, p = 0.6 at the endpoint.
InverseSensorModel laser_weak_hit_p06();
}  // namespace inverse_model_presets

}  // namespace fovx
