#include "fovx/map/ray_traversal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fovx {

RayCells ray_cells(const Vec3& origin, const Vec3& end, double resolution_m) {
  RayCells ray;
  // OctoMap keeps points, the direction and the length as floats; doing the same here makes the
  // traversal agree with OcTree::computeRayKeys cell for cell, also where the ray passes within a
  // float's rounding of a cell edge.
  const Eigen::Vector3f from = origin.cast<float>(), to = end.cast<float>();
  const CellIndex start = octomap_key(from.cast<double>(), resolution_m, "origin");
  ray.end = octomap_key(to.cast<double>(), resolution_m, "end");
  if (start == ray.end) return ray;
  // Each step moves one index by one towards the end cell: about this many cells lie before it.
  ray.traversed.reserve(static_cast<std::size_t>((ray.end - start).cwiseAbs().sum()));
  ray.traversed.push_back(start);
  const Eigen::Vector3f difference = to - from;
  // Summed left to right in float, then the square root in double, exactly as octomath::Vector3::norm.
  const float squared = difference.x() * difference.x() + difference.y() * difference.y() + difference.z() * difference.z();
  const float length = static_cast<float>(std::sqrt(static_cast<double>(squared)));
  const Eigen::Vector3f direction = difference / length;
  int step[3];
  double t_max[3], t_delta[3];
  for (int a = 0; a < 3; ++a) {
    step[a] = direction(a) > 0.0f ? 1 : (direction(a) < 0.0f ? -1 : 0);
    if (step[a] == 0) {
      t_max[a] = t_delta[a] = std::numeric_limits<double>::max();
      continue;
    }
    // The border of the start cell the ray leaves through: the cell centre plus half a cell.
    const double centre = (start(a) - (1 << 15) + 0.5) * resolution_m;
    const double border = centre + static_cast<float>(step[a] * resolution_m * 0.5);
    t_max[a] = (border - from(a)) / direction(a);
    t_delta[a] = resolution_m / std::abs(direction(a));
  }
  CellIndex current = start;
  while (true) {
    const int a = t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
    current(a) += step[a];
    t_max[a] += t_delta[a];
    if (current == ray.end) break;
    if (std::min({t_max[0], t_max[1], t_max[2]}) > length) break;
    ray.traversed.push_back(current);
  }
  return ray;
}

}  // namespace fovx
