#include "fovx/sensors/camera.hpp"

#include <string>

#include "fovx/core/error_context.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/sensors/camera_model.hpp"

namespace fovx {
namespace {

std::string field(std::string_view argument, const char* name) { return std::string(argument) + "." + name; }

// The distortion polynomial overflows for an ideal pixel beyond about 10⁴⁴ px from the principal point.
Vec2 observed_pixel(const Camera& camera, const Vec2& q_ideal_px) {
  return with_inputs_named({"distortion_px", "q_observed_px"}, "q_px",
                           "the distortion of q_ideal_px = K·p_c/z_c, from fx_px, fy_px, cx_px, cy_px, k1, k2, k3, p1, p2 and p_c",
                           [&] { return distort(camera.distortion_px(), camera.principal_point_px(), q_ideal_px); });
}

void require_level(int level) {
  if (level < 0 || level > 16) throw InvalidArgument("level", "must lie in [0, 16]");
}

}  // namespace

Mat3 Camera::camera_matrix() const {
  Mat3 K;
  K << fx_px, skew_px, cx_px, 0.0, fy_px, cy_px, 0.0, 0.0, 1.0;
  return K;
}

Camera camera_from_interior_orientation(const CameraIntrinsics& intrinsics, int width_px, int height_px,
                                        const OpenCvDistortion& distortion) {
  const Mat3 K = camera_matrix(intrinsics);
  return Camera{width_px, height_px, K(0, 0), K(1, 1), K(0, 1), K(0, 2), K(1, 2), distortion};
}

DistortionCoefficients Camera::distortion_px() const { return distortion_from_opencv(distortion, fx_px, "fx_px"); }

void require_valid_camera(const Camera& camera, std::string_view argument) {
  if (camera.width_px < 1) throw InvalidArgument(field(argument, "width_px"), "must be ≥ 1");
  if (camera.height_px < 1) throw InvalidArgument(field(argument, "height_px"), "must be ≥ 1");
  require_positive(camera.fx_px, field(argument, "fx_px"));
  require_positive(camera.fy_px, field(argument, "fy_px"));
  require_finite(camera.skew_px, field(argument, "skew_px"));
  require_finite(camera.cx_px, field(argument, "cx_px"));
  require_finite(camera.cy_px, field(argument, "cy_px"));
  const OpenCvDistortion& d = camera.distortion;
  require_finite(d.k1, field(argument, "distortion.k1"));
  require_finite(d.k2, field(argument, "distortion.k2"));
  require_finite(d.p1, field(argument, "distortion.p1"));
  require_finite(d.p2, field(argument, "distortion.p2"));
  require_finite(d.k3, field(argument, "distortion.k3"));
}

Camera camera_at_pyramid_level(const Camera& camera, int level, PyramidDownsampling downsampling) {
  require_valid_camera(camera, "camera");
  require_level(level);
  Camera c = camera;
  const double shift = downsampling == PyramidDownsampling::gaussian ? 0.0 : 0.5;
  for (int k = 0; k < level; ++k) {
    c.fx_px /= 2.0;
    c.fy_px /= 2.0;
    c.cx_px = (c.cx_px - shift) / 2.0;
    c.cy_px = (c.cy_px - shift) / 2.0;
    c.width_px = downsampling == PyramidDownsampling::gaussian ? (c.width_px + 1) / 2 : c.width_px / 2;
    c.height_px = downsampling == PyramidDownsampling::gaussian ? (c.height_px + 1) / 2 : c.height_px / 2;
    if (c.width_px < 1 || c.height_px < 1) throw InvalidArgument("level", "leaves no pixel of the image");
    if (!(c.fx_px > 0.0 && c.fy_px > 0.0)) throw InvalidArgument("fx_px, fy_px", "halved to the level, a focal length underflows to 0");
  }
  return c;
}

Vec2 full_resolution_pixel(const Vec2& q_level_px, int level, PyramidDownsampling downsampling) {
  require_finite(q_level_px, "q_level_px");
  require_level(level);
  const double shift = downsampling == PyramidDownsampling::gaussian ? 0.0 : 0.5;
  Vec2 q = q_level_px;
  for (int k = 0; k < level; ++k) q = 2.0 * q + Vec2(shift, shift);
  return q;
}

ImageProjection project_camera_frame_point(const Camera& camera, const Vec3& p_c) {
  ImageProjection result;
  result.p_c = p_c;
  const auto ideal = project_camera_point(camera.camera_matrix(), result.p_c);
  if (!ideal) return result;
  result.q_ideal_px = *ideal;
  result.q_px = observed_pixel(camera, *ideal);
  const bool inside = result.q_px.x() >= -0.5 && result.q_px.x() < camera.width_px - 0.5 && result.q_px.y() >= -0.5 &&
                      result.q_px.y() < camera.height_px - 0.5;
  result.status = inside ? ProjectionStatus::in_image : ProjectionStatus::outside_image;
  return result;
}

Vec2 ideal_pixel(const Camera& camera, const Vec2& q_observed_px) {
  // undistort names its coefficients A1 … r0_px; a camera's come from these.
  return with_inputs_named({"q_observed_px"}, "q_observed_px", "the camera's fx_px, cx_px, cy_px, k1, k2, k3, p1, p2",
                           [&] { return undistort(camera.distortion_px(), camera.principal_point_px(), q_observed_px); });
}

PixelGrid pixel_grid(const Camera& camera) {
  const Mat3 K = camera.camera_matrix();
  const DistortionCoefficients k = camera.distortion_px();
  const Vec2 principal = camera.principal_point_px();
  PixelGrid grid;
  const auto pixels = static_cast<std::size_t>(camera.width_px) * static_cast<std::size_t>(camera.height_px);
  grid.q_ideal_px.reserve(pixels);
  grid.ray_c.reserve(pixels);
  for (int v = 0; v < camera.height_px; ++v) {
    for (int u = 0; u < camera.width_px; ++u) {
      grid.q_ideal_px.push_back(undistort(k, principal, Vec2(u, v)));
      grid.ray_c.push_back(ray_c_from_pixel(K, grid.q_ideal_px.back()));
    }
  }
  return grid;
}

}  // namespace fovx
