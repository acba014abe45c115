#pragma once
// spec: EQ-4.10, EQ-4.11, EQ-4.12, EQ-4.13, EQ-4.14, ALG-fused-significance (spec/4.5-competitive-fusion.md)
// — §4.5.1: how much an approximated point may tell the map. Its model is the laser's with σ_E for σ_l
// and one significance η that the distance from the laser data and the range from the camera reduce.

#include "fovx/sensors/inverse_sensor_model.hpp"

namespace fovx {

/// The inverse sensor model of an approximated point: the laser model with σ_E (EQ-4.9, ≥ σ_l of the
/// laser) for σ_l, the combined η (ALG-fused-significance) for η_l and Z_max,F for Z_max; its object term
/// is EQ-2.25 with these (object_probability). Z_max,F = +∞ (Table 4.2's camera, ERR-4.22) is carried as
/// the largest double: every finite range lies below it, so eq. 2.27 never applies, as with no limit.
/// An InvalidArgument names sigma_e_m below the laser's σ_l, eta_point outside [0, η_max(σ_E)] of
/// EQ-2.26, z_max_f_m NaN or not positive, or what the laser's model lacks.
/// spec: EQ-4.10
InverseSensorModel approximated_point_model(const InverseSensorModel& laser, double sigma_e_m, double eta_point, double z_max_f_m);

/// η_d = η_l·min(1, |kl|/|kp̃|): η_l inside the laser trapezoid (|kp̃| ≤ |kl|), falling outside, never above
/// η_l (ERR-4.10: k the leg point farther from p̃). Lengths ≥ 0 and finite, η_l ≥ 0.
/// spec: EQ-4.11
double eta_by_distance(double eta_l, double kl_m, double kp_m);

/// a = b·Z_a/Z_b: the size at the image distance Z_a of an object of size b at range Z_b (Z_a, Z_b > 0).
/// spec: EQ-4.12
double intercept_size_m(double b_m, double z_a_m, double z_b_m);

/// n(Z) = f/Z, the camera's pixels per metre at range Z (f > 0 in pixels, Z > 0).
/// spec: EQ-4.13
double pixels_per_metre(double f_px, double z_m);

/// η(Z) = η_l for Z ≤ Z_min, η_l·n(Z)/n(Z_min) = η_l·Z_min/Z beyond (ERR-4.11); Z, Z_min > 0, η_l ≥ 0.
/// spec: EQ-4.14
double eta_by_range(double eta_l, double z_m, double z_min_m);

/// How the two reductions of η_l combine (ERR-4.16).
enum class SignificanceCombination {
  product,  ///< η = η_l·(η_d/η_l)·(η(Z)/η_l): the reductions independent (default)
  minimum,  ///< η = min(η_d, η(Z))
};

/// The one η of an approximated point from η_l and its reductions η_d, η(Z) ∈ [0, η_l]; never above
/// either reduction, so never above η_l. η_l = 0 gives 0.
/// spec: ALG-fused-significance
double fused_significance(double eta_l, double eta_d, double eta_z, SignificanceCombination combination);

}  // namespace fovx
