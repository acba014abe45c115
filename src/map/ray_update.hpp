#pragma once
// spec: ALG-ray-update (spec/2.5-occupancy.md) — what one laser measurement says about each cell its
// ray passes: the inverse sensor model of §2.3.2 evaluated at that cell's distance.

#include <vector>

#include "fovx/map/ray_traversal.hpp"
#include "fovx/sensors/inverse_sensor_model.hpp"

namespace fovx {

/// One cell's share of a measurement.
struct CellUpdate {
  CellIndex key;     ///< OctoMap key
  double z_m = 0.0;  ///< the distance along the ray at which the model was evaluated
  double p = 0.5;    ///< occupancy probability of the measurement for this cell, in (0, 1)
};

/// The updates of one measurement from origin to end (range Z_p = |end − origin|):
/// - a hit (Z_p ≤ Z_max): every traversed cell at the midpoint of the ray's chord through it, the end
///   cell at Z_p (so a hit with the laser_hit_p08 model adds p = 0.8 to its cell);
/// - a reading beyond the range (Z_p > Z_max): the ray is cut at Z_max and every cell it passes gets
///   p_free (eq. 2.27); the cell at Z_max gets nothing.
/// A model whose peak is 1 (infinite log-odds) is rejected, naming eta.
/// spec: ALG-ray-update
std::vector<CellUpdate> ray_update(const Vec3& origin, const Vec3& end, double resolution_m, const InverseSensorModel& model);

}  // namespace fovx
