#include "fovx/fusion/laser_distance.hpp"

#include <algorithm>

#include "fovx/core/error_context.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/fusion/snapshot.hpp"

namespace fovx {

std::optional<LaserDistance> laser_distance_on_plane(const LaserTrapezoid& trapezoid, const Plane& plane_c, const Vec3& p_c,
                                                     const SnapshotView& view) {
  require_finite(p_c, "p_c");
  require_finite(trapezoid.u_min, "trapezoid.u_min");
  require_finite(trapezoid.u_max, "trapezoid.u_max");
  require_finite(trapezoid.upper.point, "trapezoid.upper.point");
  require_finite(trapezoid.upper.direction, "trapezoid.upper.direction");
  require_finite(trapezoid.lower.point, "trapezoid.lower.point");
  require_finite(trapezoid.lower.direction, "trapezoid.lower.direction");
  if (!(trapezoid.u_min <= trapezoid.u_max)) {
    throw InvalidArgument("trapezoid.u_max", "must not lie below trapezoid.u_min (" + number_text(trapezoid.u_min) + ")");
  }
  require_valid_plane(plane_c, "plane_c");
  const Camera edge_camera = camera_at_pyramid_level(view.camera, 1);
  const ImageProjection q =
      with_inputs_named({"q_px"}, "p_c", "its pixel in the edge image", [&] { return project_camera_frame_point(edge_camera, p_c); });
  if (q.status == ProjectionStatus::behind_camera) return std::nullopt;
  // The legs end at the bases: beside the trapezoid the nearest base stands in for q's line.
  const double u = std::clamp(search_coordinates(q.q_px, view.axis).x(), trapezoid.u_min, trapezoid.u_max);
  // The leg's pixel at u, named by the leg: a huge leg point overflows on its way to full resolution.
  const auto on_plane = [&](const Line2& leg, const char* point, const char* direction) {
    const Vec2 q_leg_px = search_coordinates(Vec2(u, leg_row_px(leg, u, direction)), view.axis);
    require_finite_result(full_resolution_pixel(q_leg_px, 1), point, "the leg's point and direction, at full resolution");
    return with_inputs_named({"q_edge_px", "q_observed_px"}, point, "the leg's pixel at u, from its point and direction",
                             [&] { return backprojected_corner(view.camera, plane_c, q_leg_px, view.polygon); });
  };
  const PolygonCorner a = on_plane(trapezoid.upper, "trapezoid.upper.point", "trapezoid.upper.direction");
  const PolygonCorner b = on_plane(trapezoid.lower, "trapezoid.lower.point", "trapezoid.lower.direction");
  const auto placed = [](const PolygonCorner& c) { return c.status == CornerStatus::valid || c.status == CornerStatus::far; };
  if (!placed(a) || !placed(b)) return std::nullopt;
  const bool a_farther = (a.p_c - p_c).norm() >= (b.p_c - p_c).norm();
  const Vec3& k = a_farther ? a.p_c : b.p_c;
  const Vec3& l = a_farther ? b.p_c : a.p_c;
  return LaserDistance{(k - l).norm(), (k - p_c).norm(), k, l};
}

}  // namespace fovx
