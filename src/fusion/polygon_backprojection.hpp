#pragma once
// spec: ALG-polygon-backprojection (spec/4.4-cooperative-fusion.md) — §4.4.3: a segment's trapezoid
// corners carried from the edge image onto its plane, the finite polygon Ê_O.

#include <array>
#include <limits>
#include <optional>

#include "fovx/fusion/segment_planes.hpp"
#include "fovx/sensors/camera.hpp"

namespace fovx {

struct PolygonParameters {
  double grazing_angle_rad = 0.03490658503988659;  ///< θ_graze = 2°: rays meeting the plane flatter are rejected
  /// Z_max,F: the camera has no range limit (Table 4.2, ERR-4.22), so no meeting is far by default; the
  /// laser's 30 m of earlier versions is an option.
  double max_range_m = std::numeric_limits<double>::infinity();
};

/// Rejects θ_graze outside [0, π/2] and Z_max,F that is NaN or not positive (+∞ is Table 4.2's camera),
/// naming argument.grazing_angle_rad or argument.max_range_m.
void require_valid_polygon_parameters(const PolygonParameters& parameters, std::string_view argument);

enum class CornerStatus {
  valid,
  behind,   ///< the ray meets the plane behind the camera (or never)
  grazing,  ///< at less than θ_graze
  far,      ///< beyond Z_max,F
};

struct PolygonCorner {
  Vec2 q_ideal_px = Vec2::Zero();  ///< undistorted full-resolution pixel
  Vec3 ray_c = Vec3::UnitZ();      ///< the unit ray of ALG-pixel-ray
  Vec3 p_c = Vec3::Zero();         ///< the meeting with the plane (set for valid and far corners)
  CornerStatus status = CornerStatus::behind;
};

/// The meeting of the ray along ray_c (any length, z > 0) with the plane, p = d·(n·m)/(n·d), and its status.
/// Throws InvalidArgument for a plane or parameters that would make it non-finite.
/// spec: ALG-polygon-backprojection
PolygonCorner corner_on_plane(const Vec2& q_ideal_px, const Vec3& ray_c, const Plane& plane, const PolygonParameters& parameters);

/// A trapezoid corner of the edge image (pyramid level 1, distorted) on the plane: to full resolution
/// (ALG-pyramid-camera), undistorted (ALG-undistort), as a ray (ALG-pixel-ray), met with the plane.
/// camera is the full-resolution camera.
/// spec: ALG-polygon-backprojection
PolygonCorner backprojected_corner(const Camera& camera, const Plane& plane, const Vec2& q_edge_px, const PolygonParameters& parameters);

/// Ê_O: the plane and its four corners, in the trapezoid's order.
struct SurfacePolygon {
  Plane plane;
  std::array<PolygonCorner, 4> corners;
};

/// Whether the camera ray through the ideal pixel q belongs to the polygon: q inside the quadrilateral of
/// the corners' ideal pixels (boundary included) and the ray meeting the plane in front of the camera;
/// returns that meeting's range |p_c| then.
/// spec: ALG-polygon-backprojection
std::optional<double> polygon_range_m(const SurfacePolygon& polygon, const Vec2& q_ideal_px, const Vec3& ray_c);

}  // namespace fovx
