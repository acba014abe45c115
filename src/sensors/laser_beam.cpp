#include "fovx/sensors/laser_beam.hpp"

#include <cmath>
#include <numbers>

#include "fovx/core/require.hpp"

namespace fovx {
namespace {

double rayleigh_range_m(double waist_radius_m, double wavelength_m) {
  return std::numbers::pi * waist_radius_m * waist_radius_m / wavelength_m;
}

}  // namespace

double beam_radius_gaussian_m(double waist_radius_m, double wavelength_m, double range_m) {
  require_positive(waist_radius_m, "waist_radius_m");
  require_positive(wavelength_m, "wavelength_m");
  require_non_negative(range_m, "range_m");
  return waist_radius_m * std::hypot(1.0, range_m / rayleigh_range_m(waist_radius_m, wavelength_m));
}

double beam_diameter_far_field_m(double divergence_full_angle_rad, double range_m) {
  require_positive(divergence_full_angle_rad, "divergence_full_angle_rad");
  require_in_range(divergence_full_angle_rad, 0.0, std::nextafter(std::numbers::pi, 0.0), "divergence_full_angle_rad");
  require_non_negative(range_m, "range_m");
  // 2·tan(γ/2) first: 2·range would overflow before the small factor brings it back (range 1e308 m).
  return range_m * (2.0 * std::tan(0.5 * divergence_full_angle_rad));
}

double divergence_full_angle_rad(double waist_radius_m, double wavelength_m) {
  require_positive(waist_radius_m, "waist_radius_m");
  require_positive(wavelength_m, "wavelength_m");
  return 2.0 * std::atan(wavelength_m / (std::numbers::pi * waist_radius_m));
}

double far_field_range_m(double waist_radius_m, double wavelength_m, double relative_tolerance) {
  require_positive(waist_radius_m, "waist_radius_m");
  require_positive(wavelength_m, "wavelength_m");
  require_in_range(relative_tolerance, std::nextafter(0.0, 1.0), std::nextafter(1.0, 0.0), "relative_tolerance");
  // far/gaussian = x/√(1+x²) with x = Z/Z_R; it reaches 1−ε at x = (1−ε)/√(1−(1−ε)²).
  const double ratio = 1.0 - relative_tolerance;
  return rayleigh_range_m(waist_radius_m, wavelength_m) * ratio / std::sqrt(1.0 - ratio * ratio);
}

double spot_area_m2(double beam_diameter_m) {
  require_non_negative(beam_diameter_m, "beam_diameter_m");
  return std::numbers::pi * 0.25 * beam_diameter_m * beam_diameter_m;
}

}  // namespace fovx
