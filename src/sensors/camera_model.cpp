#include "fovx/sensors/camera_model.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <numbers>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {
namespace {

void require_camera_matrix(const Mat3& K) {
  require_finite(K, "K");
  if (K(1, 0) != 0.0 || K(2, 0) != 0.0 || K(2, 1) != 0.0 || K(2, 2) != 1.0) {
    throw InvalidArgument("K", "must be upper triangular with K(2,2) = 1");
  }
  if (K(0, 0) <= 0.0 || K(1, 1) <= 0.0) throw InvalidArgument("K", "needs positive focal lengths K(0,0), K(1,1)");
}

std::optional<Vec2> dehomogenised(const Vec3& q) {
  if (!(q.z() > 0.0)) return std::nullopt;
  return Vec2(q.x() / q.z(), q.y() / q.z());
}

}  // namespace

Mat3 camera_matrix(const CameraIntrinsics& in) {
  require_positive(in.camera_constant_m, "camera_constant_m");
  require_positive(in.pixel_pitch_x_m, "pixel_pitch_x_m");
  require_positive(in.pixel_pitch_y_m, "pixel_pitch_y_m");
  require_in_range(in.axis_angle_rad, 0.0, std::numbers::pi, "axis_angle_rad");
  if (in.axis_angle_rad == 0.0 || in.axis_angle_rad == std::numbers::pi) {
    throw InvalidArgument("axis_angle_rad", "must lie strictly inside (0, π)");
  }
  require_finite(in.x0_px, "x0_px");
  require_finite(in.y0_px, "y0_px");
  const double fx = in.camera_constant_m / in.pixel_pitch_x_m;
  const double fy = in.camera_constant_m / in.pixel_pitch_y_m;
  Mat3 K;
  K << fx, -fx / std::tan(in.axis_angle_rad), in.x0_px, 0, fy / std::sin(in.axis_angle_rad), in.y0_px, 0, 0, 1;
  return K;
}

Mat34 projection_matrix(const Mat3& K, const Mat4& T_o_from_c) {
  require_camera_matrix(K);
  require_rigid_transform(T_o_from_c, "T_o_from_c");
  const Mat3 R_c_from_o = T_o_from_c.topLeftCorner<3, 3>().transpose();
  Mat34 camera_from_world;
  camera_from_world << Mat3::Identity(), -T_o_from_c.topRightCorner<3, 1>();
  return K * R_c_from_o * camera_from_world;
}

std::optional<Vec2> project_world_point(const Mat34& P, const Vec3& p_o) {
  require_finite(P, "P");
  require_finite(p_o, "p_o");
  // P is defined up to a scale of either sign: the point is in front when w·sign(det M) > 0 (ERR-2.23).
  const double det_m = P.leftCols<3>().determinant();
  if (!(std::abs(det_m) > 1e-12 * std::pow(P.leftCols<3>().norm(), 3))) {
    throw InvalidArgument("P", "its left 3×3 block is singular: not the matrix of a finite camera");
  }
  const Vec3 q = P * p_o.homogeneous();
  return dehomogenised(det_m > 0.0 ? q : Vec3(-q));
}

std::optional<Vec2> project_camera_point(const Mat3& K, const Vec3& p_c) {
  require_camera_matrix(K);
  require_finite(p_c, "p_c");
  Vec3 q = K * p_c;
  if (!q.allFinite()) {
    // The projection does not change when p_c is scaled by a positive factor; a power of two scales
    // exactly, so a far point whose K·p_c overflows gets the image point it has.
    const int exponent = std::ilogb(p_c.cwiseAbs().maxCoeff());
    q = K * (std::ldexp(1.0, -exponent) * p_c);
  }
  const auto q_px = dehomogenised(q);
  if (q_px) require_finite_result(*q_px, "q_px", "K, i.e. fx_px, fy_px, cx_px, cy_px, and p_c");
  return q_px;
}

Vec3 ray_c_from_pixel(const Mat3& K, const Vec2& q_px) {
  require_camera_matrix(K);
  require_finite(q_px, "q_px");
  const Vec3 ray_c = (K.inverse() * q_px.homogeneous()).normalized();
  require_finite_result(ray_c, "ray_c", "K, i.e. fx_px, fy_px, cx_px, cy_px, and q_px");
  return ray_c;
}

}  // namespace fovx
