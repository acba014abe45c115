#pragma once
// spec: EQ-2.18 (spec/2.3-sensors.md) — received intensity, and the remissions of Table 2.1.

namespace fovx {

/// Remission ρ of Table 2.1 (1 = a white Lambertian reference; above 1 for directed and retro-reflection,
/// see ERR-2.10).
namespace remission {
inline constexpr double matt_black_cardboard = 0.10;
inline constexpr double grey_cardboard = 0.20;
inline constexpr double tree_trunk = 0.40;
inline constexpr double matt_white_paper = 0.80;
inline constexpr double bare_aluminium_or_steel_low = 1.10;
inline constexpr double bare_aluminium_or_steel_high = 1.50;
inline constexpr double reflector_at_least = 20.0;
}  // namespace remission

/// I = k·ρ·cos Θ / Z² with an explicit scale k (the print has only "∝").
struct IntensityInputs {
  double scale = 1.0;          ///< k > 0, in intensity units · m²
  double remission = 0.0;      ///< ρ ≥ 0
  double incidence_rad = 0.0;  ///< Θ between beam and surface normal, [0, π/2]
  double range_m = 1.0;        ///< Z > 0
};

/// spec: EQ-2.18
double received_intensity(const IntensityInputs& in);

}  // namespace fovx
