#include "fovx/fusion/polygon_backprojection.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fovx/core/require.hpp"

#include "fovx/sensors/camera_model.hpp"

namespace fovx {
namespace {

// Meeting parameter of p = t·d with the plane n·(p − m) = 0; NaN when the ray runs parallel to it.
double meeting_parameter(const Plane& plane, const Vec3& ray_c) {
  const double along = plane.normal.dot(ray_c);
  return along == 0.0 ? NAN : plane.normal.dot(plane.centroid) / along;
}

// Crossing-number test with the boundary counted inside (the corners' cyclic order may be either sense).
bool quadrilateral_contains(const std::array<PolygonCorner, 4>& corners, const Vec2& q) {
  bool inside = false;
  for (std::size_t i = 0, j = 3; i < 4; j = i++) {
    const Vec2& a = corners[i].q_ideal_px;
    const Vec2& b = corners[j].q_ideal_px;
    const Vec2 ab = b - a, aq = q - a;
    const double cross = ab.x() * aq.y() - ab.y() * aq.x();
    if (cross == 0.0 && aq.dot(q - b) <= 0.0) return true;
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < a.x() + (q.y() - a.y()) * ab.x() / ab.y()) inside = !inside;
  }
  return inside;
}

}  // namespace

void require_valid_polygon_parameters(const PolygonParameters& parameters, std::string_view argument) {
  require_in_range(parameters.grazing_angle_rad, 0.0, std::numbers::pi / 2, argument, ".grazing_angle_rad");
  require_positive_or_infinite(parameters.max_range_m, argument, ".max_range_m");
}

PolygonCorner corner_on_plane(const Vec2& q_ideal_px, const Vec3& ray_c, const Plane& plane, const PolygonParameters& parameters) {
  require_valid_plane(plane, "plane");
  require_valid_polygon_parameters(parameters, "parameters");
  require_finite(q_ideal_px, "q_ideal_px");
  require_finite(ray_c, "ray_c");
  PolygonCorner corner{q_ideal_px, ray_c, Vec3::Zero(), CornerStatus::behind};
  const double t = meeting_parameter(plane, ray_c);
  if (!(t > 0.0)) return corner;
  const double incidence_rad = std::asin(std::min(1.0, std::abs(plane.normal.dot(ray_c)) / ray_c.norm()));
  if (incidence_rad < parameters.grazing_angle_rad) {
    corner.status = CornerStatus::grazing;
    return corner;
  }
  corner.p_c = t * ray_c;
  corner.status = corner.p_c.norm() > parameters.max_range_m ? CornerStatus::far : CornerStatus::valid;
  return corner;
}

PolygonCorner backprojected_corner(const Camera& camera, const Plane& plane, const Vec2& q_edge_px, const PolygonParameters& parameters) {
  require_finite(q_edge_px, "q_edge_px");
  const Vec2 q_observed = full_resolution_pixel(q_edge_px, 1);
  require_finite_result(q_observed, "q_edge_px", "q_edge_px, doubled to full resolution");
  const Vec2 q_ideal = ideal_pixel(camera, q_observed);
  return corner_on_plane(q_ideal, ray_c_from_pixel(camera.camera_matrix(), q_ideal), plane, parameters);
}

std::optional<double> polygon_range_m(const SurfacePolygon& polygon, const Vec2& q_ideal_px, const Vec3& ray_c) {
  if (!quadrilateral_contains(polygon.corners, q_ideal_px)) return std::nullopt;
  const double t = meeting_parameter(polygon.plane, ray_c);
  if (!(t > 0.0)) return std::nullopt;
  return t * ray_c.norm();
}

}  // namespace fovx
