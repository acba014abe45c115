#pragma once
// spec: EQ-2.28 … EQ-2.31, ALG-pixel-ray (spec/2.3-sensors.md) — the pinhole camera.
// Pixel coordinates: u to the right, v down, (0, 0) at the centre of the top-left pixel.

#include <Eigen/Core>
#include <numbers>
#include <optional>

#include "fovx/geometry/types.hpp"

namespace fovx {

using Mat34 = Eigen::Matrix<double, 3, 4>;

/// The interior orientation of eq. 2.29.
struct CameraIntrinsics {
  double camera_constant_m = 3.248e-3;           ///< c, distance of the projection centre from the image plane, > 0
  double pixel_pitch_x_m = 5.6e-6;               ///< s_x, > 0
  double pixel_pitch_y_m = 5.6e-6;               ///< s_y, > 0
  double axis_angle_rad = std::numbers::pi / 2;  ///< Θ between the image axes, (0, π); π/2 = no shear
  double x0_px = 319.5;                          ///< principal point H
  double y0_px = 239.5;
};

/// K = [c/s_x  −(c/s_x)·cot Θ  x0; 0  (c/s_y)/sin Θ  y0; 0 0 1].
/// spec: EQ-2.29
Mat3 camera_matrix(const CameraIntrinsics& intrinsics);

/// P = K·R_o_from_cᵀ·[I | −t_o_c] for the camera pose T_o_from_c (the printed R_oc, t_oc).
/// spec: EQ-2.30
Mat34 projection_matrix(const Mat3& K, const Mat4& T_o_from_c);

/// q = P·[p_o; 1], dehomogenised; nullopt for a point on or behind the camera plane (no image point).
/// P counts only up to scale, of either sign: in front means w·sign(det M) > 0 for P = [M | p₄] (ERR-2.23).
/// A singular M (no finite camera) is rejected, naming P.
/// spec: EQ-2.28
std::optional<Vec2> project_world_point(const Mat34& P, const Vec3& p_o);

/// q = K·p_c for a camera at the origin of o, dehomogenised; nullopt for z_c ≤ 0.
/// spec: EQ-2.31
std::optional<Vec2> project_camera_point(const Mat3& K, const Vec3& p_c);

/// The unit direction in c of the ray through pixel q (z > 0): K⁻¹·[q; 1], normalised.
/// spec: ALG-pixel-ray
Vec3 ray_c_from_pixel(const Mat3& K, const Vec2& q_px);

}  // namespace fovx
