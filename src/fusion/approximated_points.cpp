#include "fovx/fusion/approximated_points.hpp"

#include <cmath>
#include <optional>
#include <string>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {
namespace {

struct Meeting {
  int polygon = -1;
  double range_m = INFINITY;
};

// The ideal-pixel box of a polygon's corners: a direction outside it cannot belong to the polygon, which
// spares most of the exact tests (the boundary counts inside for both).
struct PixelBox {
  Vec2 lo = Vec2::Zero();
  Vec2 hi = Vec2::Zero();
  bool holds(const Vec2& q) const { return q.x() >= lo.x() && q.x() <= hi.x() && q.y() >= lo.y() && q.y() <= hi.y(); }
};

std::vector<PixelBox> pixel_boxes(const std::vector<SurfacePolygon>& polygons) {
  std::vector<PixelBox> boxes;
  for (const SurfacePolygon& p : polygons) {
    PixelBox box{p.corners[0].q_ideal_px, p.corners[0].q_ideal_px};
    for (const PolygonCorner& c : p.corners) {
      box.lo = box.lo.cwiseMin(c.q_ideal_px);
      box.hi = box.hi.cwiseMax(c.q_ideal_px);
    }
    boxes.push_back(box);
  }
  return boxes;
}

Meeting nearest_meeting(const std::vector<SurfacePolygon>& polygons, const std::vector<PixelBox>& boxes, const Vec2& q_ideal_px,
                        const Vec3& d) {
  Meeting best;
  for (std::size_t k = 0; k < polygons.size(); ++k) {
    if (!boxes[k].holds(q_ideal_px)) continue;
    const std::optional<double> r = polygon_range_m(polygons[k], q_ideal_px, d);
    if (r && *r < best.range_m) best = Meeting{static_cast<int>(k), *r};
  }
  return best;
}

bool inside_image(const Camera& camera, const Vec2& q) {
  return q.x() >= -0.5 && q.x() < camera.width_px - 0.5 && q.y() >= -0.5 && q.y() < camera.height_px - 0.5;
}

// Δ_s as given, or the camera's angular resolution 1/f_x for 0.
double grid_step_rad(const Camera& camera, double step_rad) {
  require_finite(step_rad, "parameters.step_rad");
  if (step_rad < 0.0) throw InvalidArgument("parameters.step_rad", "must be > 0 (or 0 for 1/f_x)");
  return step_rad == 0.0 ? 1.0 / camera.fx_px : step_rad;
}

}  // namespace

int grid_index_bound(const Camera& camera, double step_rad) {
  require_valid_camera(camera, "camera");
  const double step = grid_step_rad(camera, step_rad);
  // The borders of the pixel areas [−½, w − ½) × [−½, h − ½) that inside_image tests.
  const double extent_px =
      std::max({camera.cx_px + 0.5, camera.width_px - 0.5 - camera.cx_px, camera.cy_px + 0.5, camera.height_px - 0.5 - camera.cy_px}) +
      std::abs(camera.skew_px);
  // Bounded, so that a tiny step neither overflows the int nor asks for billions of rays.
  const double bound = std::ceil(std::atan(extent_px / std::min(camera.fx_px, camera.fy_px)) / step) + 1.0;
  if (!(bound <= 20000.0)) throw InvalidArgument("parameters.step_rad", "is too fine: more than 40 001 rays along a side of the grid");
  return static_cast<int>(bound);
}

Vec3 grid_direction_c(double theta_rad, double phi_rad) {
  return Vec3(std::sin(theta_rad) * std::cos(phi_rad), std::sin(phi_rad), std::cos(theta_rad) * std::cos(phi_rad));
}

ApproximatedPoints approximated_points(const std::vector<SurfacePolygon>& polygons, const Camera& camera,
                                       const Transform<frame::o, frame::c>& T_o_from_c, const SamplingParameters& parameters) {
  require_valid_camera(camera, "camera");
  require_valid_polygon_parameters(parameters.polygon, "parameters.polygon");
  for (std::size_t k = 0; k < polygons.size(); ++k) {
    const std::string polygon = "polygons[" + std::to_string(k) + "]";
    require_valid_plane(polygons[k].plane, polygon + ".plane");
    for (const PolygonCorner& corner : polygons[k].corners) require_finite(corner.q_ideal_px, polygon + ".corners.q_ideal_px");
  }
  const int i_bound = grid_index_bound(camera, parameters.step_rad);
  const double step = grid_step_rad(camera, parameters.step_rad);
  const Mat3 K = camera.camera_matrix();
  const std::vector<PixelBox> boxes = pixel_boxes(polygons);
  ApproximatedPoints out;
  for (int j = -i_bound; j <= i_bound; ++j) {
    for (int i = -i_bound; i <= i_bound; ++i) {
      const Vec3 d = grid_direction_c(i * step, j * step);
      if (!(d.z() > 0.0)) continue;
      const Vec3 projected = K * d;
      const Vec2 q(projected.x() / projected.z(), projected.y() / projected.z());
      if (!inside_image(camera, q)) continue;
      ++out.directions;
      const Meeting m = nearest_meeting(polygons, boxes, q, d);
      if (m.polygon < 0) {
        ++out.no_polygon;
        continue;
      }
      const PolygonCorner c = corner_on_plane(q, d, polygons[static_cast<std::size_t>(m.polygon)].plane, parameters.polygon);
      if (c.status == CornerStatus::grazing) ++out.grazing;
      if (c.status == CornerStatus::far) ++out.far;
      if (c.status != CornerStatus::valid) continue;
      out.points.push_back(ApproximatedPoint{c.p_c, T_o_from_c * c.p_c, m.polygon, c.p_c.norm()});
    }
  }
  return out;
}

}  // namespace fovx
