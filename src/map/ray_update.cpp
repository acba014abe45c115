#include "fovx/map/ray_update.hpp"

#include <algorithm>
#include <cmath>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {
namespace {

// The midpoint of the ray's chord through a cell, as a distance from the origin (slab method).
double chord_midpoint_m(const CellIndex& key, const Vec3& origin, const Vec3& direction, double length, double resolution_m) {
  const Vec3 lo = (key.cast<double>() - Vec3::Constant(1 << 15)) * resolution_m;
  double t0 = 0.0, t1 = length;
  for (int a = 0; a < 3; ++a) {
    if (direction(a) == 0.0) continue;
    double ta = (lo(a) - origin(a)) / direction(a), tb = (lo(a) + resolution_m - origin(a)) / direction(a);
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  // A cell the float traversal grazes within rounding has an empty chord; its entry point stands in.
  return t1 >= t0 ? 0.5 * (t0 + t1) : t0;
}

}  // namespace

std::vector<CellUpdate> ray_update(const Vec3& origin, const Vec3& end, double resolution_m, const InverseSensorModel& model) {
  if (peak_probability(model) >= 1.0) {
    throw InvalidArgument("eta", "gives p = 1 at the hit, whose log-odds are infinite: a map cannot take it");
  }
  require_finite(origin, "origin");
  require_finite(end, "end");
  const double z_p = (end - origin).norm();
  const bool beyond_range = z_p > model.z_max_m;
  const Vec3 direction = z_p > 0.0 ? Vec3((end - origin) / z_p) : Vec3::Zero();
  const Vec3 cut = beyond_range ? Vec3(origin + model.z_max_m * direction) : end;
  const double length = beyond_range ? model.z_max_m : z_p;
  const RayCells ray = ray_cells(origin, cut, resolution_m);
  std::vector<CellUpdate> updates;
  updates.reserve(ray.traversed.size() + 1);
  // peak_probability checked the model; every z lies in [0, length] ⊆ [0, Z_max], and so does z_p for a hit.
  for (const CellIndex& key : ray.traversed) {
    const double z = std::min(chord_midpoint_m(key, origin, direction, length, resolution_m), length);
    updates.push_back(CellUpdate{key, z, beyond_range ? model.p_free : hit_probability_checked_by_caller(model, z, z_p)});
  }
  if (!beyond_range) updates.push_back(CellUpdate{ray.end, z_p, hit_probability_checked_by_caller(model, z_p, z_p)});
  return updates;
}

}  // namespace fovx
