#pragma once
// spec: EQ-2.19, ALG-line-scanner-point (spec/2.3-sensors.md) — beam directions and points of a scanning LiDAR.

#include "fovx/geometry/types.hpp"

namespace fovx {

/// x = r sinΘ cosΦ, y = r sinΘ sinΦ, z = r cosΘ: polar angle Θ from z, azimuth Φ from x.
/// spec: EQ-2.19
Vec3 point_from_spherical(double range_m, double polar_rad, double azimuth_rad);

/// The line scanner's p_l(z, φ) in the l frame of spec/conventions.md: the scan plane holds the viewing
/// axis z and the horizontal axis x, so p_l = r·(sin φ, 0, cos φ) with φ from z towards +x (ERR-2.11).
/// spec: ALG-line-scanner-point
Vec3 point_l_line_scanner(double range_m, double beam_angle_rad);

}  // namespace fovx
