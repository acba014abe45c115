#pragma once
// spec: ALG-ray-traversal (spec/2.5-occupancy.md) — the cells a laser ray passes (Amanatides & Woo).

#include <vector>

#include "fovx/map/grid_index.hpp"

namespace fovx {

/// The cells from the sensor's cell to the end point, in OctoMap key space.
struct RayCells {
  std::vector<CellIndex> traversed;  ///< from the origin's cell on, in order, the end cell excluded
  CellIndex end;                     ///< the cell of the end point
};

/// 3D digital differential analyser: step into the neighbouring cell whose border the ray reaches
/// first (on ties the highest of the tied axes, as OctoMap), stop at the end cell or when the next border lies beyond the
/// end point. Empty traversed list when origin and end share a cell. The coordinates, the direction
/// and the length are rounded to float, as OctoMap stores them (spec: ALG-ray-traversal).
/// spec: ALG-ray-traversal
RayCells ray_cells(const Vec3& origin, const Vec3& end, double resolution_m);

}  // namespace fovx
