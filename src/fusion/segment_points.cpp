#include "fovx/fusion/segment_points.hpp"

#include <string>

#include "fovx/core/require.hpp"

namespace fovx {

bool trapezoid_contains(const Trapezoid& trapezoid, const Vec2& q_px) {
  const double u = q_px.x(), v = q_px.y();
  if (!(u >= trapezoid.first_u - 0.5 && u <= trapezoid.last_u + 0.5)) return false;
  return v >= leg_row_px(trapezoid.upper, u, "upper.direction") && v <= leg_row_px(trapezoid.lower, u, "lower.direction");
}

std::vector<std::vector<int>> points_of_segments(const std::vector<Trapezoid>& trapezoids, const std::vector<Vec2>& points_px) {
  std::vector<std::vector<int>> members(trapezoids.size());
  require_finite_each(points_px, "points_px");
  for (std::size_t i = 0; i < points_px.size(); ++i) {
    for (std::size_t s = 0; s < trapezoids.size(); ++s) {
      if (trapezoid_contains(trapezoids[s], points_px[i])) {
        members[s].push_back(static_cast<int>(i));
        break;
      }
    }
  }
  return members;
}

}  // namespace fovx
