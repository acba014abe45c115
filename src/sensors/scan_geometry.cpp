#include "fovx/sensors/scan_geometry.hpp"

#include <cmath>
#include <numbers>

#include "fovx/core/require.hpp"

namespace fovx {

Vec3 point_from_spherical(double range_m, double polar_rad, double azimuth_rad) {
  require_non_negative(range_m, "range_m");
  require_in_range(polar_rad, 0.0, std::numbers::pi, "polar_rad");
  require_finite(azimuth_rad, "azimuth_rad");
  return range_m * Vec3(std::sin(polar_rad) * std::cos(azimuth_rad), std::sin(polar_rad) * std::sin(azimuth_rad), std::cos(polar_rad));
}

Vec3 point_l_line_scanner(double range_m, double beam_angle_rad) {
  require_non_negative(range_m, "range_m");
  require_in_range(beam_angle_rad, -std::numbers::pi, std::numbers::pi, "beam_angle_rad");
  return range_m * Vec3(std::sin(beam_angle_rad), 0.0, std::cos(beam_angle_rad));
}

}  // namespace fovx
