#pragma once
// spec: EQ-2.14, EQ-2.15, ALG-far-field-range, EQ-2.21 (spec/2.3-sensors.md)
// Beam size along the range. Eq. 2.14 gives a radius, eq. 2.15 a diameter (ERR-2.9): the names say which.

namespace fovx {

/// Gaussian beam radius w(Z) = w0·√(1 + (λZ/(π w0²))²) at range Z, for waist radius w0 and wavelength λ.
/// spec: EQ-2.14
double beam_radius_gaussian_m(double waist_radius_m, double wavelength_m, double range_m);

/// Far-field beam diameter 2Z·tan(γ/2) at range Z for the full divergence angle γ.
/// spec: EQ-2.15
double beam_diameter_far_field_m(double divergence_full_angle_rad, double range_m);

/// The full divergence angle of the Gaussian beam of EQ-2.14: γ = 2·atan(λ/(π w0)).
/// spec: ALG-far-field-range
double divergence_full_angle_rad(double waist_radius_m, double wavelength_m);

/// The range beyond which the far-field diameter (EQ-2.15, with γ of the same beam) is within
/// relative_tolerance of the Gaussian diameter 2·w(Z): Z_R·(1−ε)/√(1−(1−ε)²), Z_R = π w0²/λ.
/// spec: ALG-far-field-range
double far_field_range_m(double waist_radius_m, double wavelength_m, double relative_tolerance);

/// Spot area π·(d/2)² of a beam of diameter d.
/// spec: EQ-2.21
double spot_area_m2(double beam_diameter_m);

}  // namespace fovx
