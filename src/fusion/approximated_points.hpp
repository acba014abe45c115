#pragma once
// spec: ALG-approximated-points (spec/4.5-competitive-fusion.md) — §4.5.1, p. 141: a snapshot's polygons
// sampled from the camera on an equal-angle grid of directions, the approximated points p̃.

#include <vector>

#include "fovx/fusion/polygon_backprojection.hpp"

namespace fovx {

struct SamplingParameters {
  double step_rad = 0.0;      ///< Δ_s; 0: the camera's angular resolution 1/f_x at full size
  PolygonParameters polygon;  ///< θ_graze and Z_max,F for the meetings
};

struct ApproximatedPoint {
  Vec3 p_c = Vec3::Zero();
  Vec3 p_o = Vec3::Zero();
  int polygon = 0;       ///< index into the snapshot's polygons
  double range_m = 0.0;  ///< Z_p̃ = |p̃_c|
};

struct ApproximatedPoints {
  std::vector<ApproximatedPoint> points;  ///< in (j, i) order: rows of φ, then θ
  long long directions = 0;               ///< grid directions whose ideal projection lies in the image
  long long no_polygon = 0;               ///< directions meeting no polygon in front of the camera
  long long grazing = 0;                  ///< nearest meeting at less than θ_graze
  long long far = 0;                      ///< nearest meeting beyond Z_max,F
};

/// The unit direction d(θ, φ) = (sin θ·cos φ, sin φ, cos θ·cos φ) in c.
/// spec: ALG-approximated-points
Vec3 grid_direction_c(double theta_rad, double phi_rad);

/// The largest |i| and |j| of the grid whose directions can reach into the image, ⌈atan(e/f)/Δ_s⌉ + 1: e is
/// the farthest image border from the principal point (plus |skew|), f the smaller focal length, Δ_s = 0
/// the default 1/f_x. More than 20 000 (40 001 directions a side) is an InvalidArgument naming
/// parameters.step_rad, as are a negative or non-finite step.
/// spec: ALG-approximated-points
int grid_index_bound(const Camera& camera, double step_rad);

/// Every direction of the grid θ_i = i·Δ_s, φ_j = j·Δ_s whose ideal projection K·d lies inside the
/// full-resolution image, met with the polygons that hold it (ALG-polygon-backprojection); the nearest
/// meeting is p̃ unless it is grazing or beyond Z_max,F (counted). camera is the full-resolution camera;
/// T_o_from_c the camera's pose at the exposure. A step ≤ 0 other than the default 0 is an InvalidArgument
/// naming parameters.step_rad.
/// spec: ALG-approximated-points
ApproximatedPoints approximated_points(const std::vector<SurfacePolygon>& polygons, const Camera& camera,
                                       const Transform<frame::o, frame::c>& T_o_from_c, const SamplingParameters& parameters);

}  // namespace fovx
