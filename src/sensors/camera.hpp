#pragma once
// spec: ALG-pyramid-camera, ALG-image-projection (spec/2.3-sensors.md, "The camera model") — the one
// description of a camera that dataset, simulator, calibration and fusion share: image size, the
// entries of K and the lens distortion of the observed image.
// Pixel coordinates: u to the right, v down, (0, 0) at the centre of the top-left pixel.

#include <string_view>
#include <vector>

#include "fovx/geometry/frame_transform.hpp"
#include "fovx/sensors/camera_model.hpp"
#include "fovx/sensors/distortion.hpp"

namespace fovx {

struct Camera {
  int width_px = 640;
  int height_px = 480;
  double fx_px = 580.0;  ///< K(0,0), > 0
  double fy_px = 580.0;  ///< K(1,1), > 0
  double skew_px = 0.0;  ///< K(0,1) = −f_x·cot Θ of EQ-2.29; 0 for rectangular pixels
  double cx_px = 319.5;  ///< principal point H
  double cy_px = 239.5;
  OpenCvDistortion distortion;  ///< of the observed image; zero for an ideal pinhole

  /// K = [fx skew cx; 0 fy cy; 0 0 1] (EQ-2.29) of the ideal image.
  Mat3 camera_matrix() const;
  Vec2 principal_point_px() const { return Vec2(cx_px, cy_px); }
  /// The distortion as eqs. 2.36–2.38 in pixels (ALG-opencv-distortion with f = fx).
  DistortionCoefficients distortion_px() const;
};

/// The camera whose K is EQ-2.29 of the interior orientation (the simulator's cameras: at Θ = π/2 the
/// skew is −f·cot(π/2) as evaluated in floating point, about −4·10⁻¹⁴ px).
/// spec: EQ-2.29
Camera camera_from_interior_orientation(const CameraIntrinsics& intrinsics, int width_px, int height_px,
                                        const OpenCvDistortion& distortion);

/// Throws InvalidArgument naming argument's field when a size is not positive, a focal length not
/// positive or a value not finite.
void require_valid_camera(const Camera& camera, std::string_view argument);

/// How one pyramid level halves the image (ERR-4.2).
enum class PyramidDownsampling {
  gaussian,      ///< cv::pyrDown: 5-tap binomial, then every other pixel; level pixel u' sits on u = 2u'
  mean_of_four,  ///< 2×2 block means (the print's words); level pixel u' sits on u = 2u' + ½
};

/// The camera of pyramid level `level` ≥ 0: f/2^level and the principal point moved with the level's
/// pixel grid (gaussian: c' = c/2, mean_of_four: c' = (c − ½)/2 per level); size ⌈w/2⌉ (gaussian) or
/// ⌊w/2⌋ (mean_of_four) per level; the distortion, defined on normalised coordinates, is unchanged.
/// spec: ALG-pyramid-camera
Camera camera_at_pyramid_level(const Camera& camera, int level, PyramidDownsampling downsampling = PyramidDownsampling::gaussian);

/// The full-resolution pixel on which the centre of pixel q_level_px of pyramid level `level` sits.
/// spec: ALG-pyramid-camera
Vec2 full_resolution_pixel(const Vec2& q_level_px, int level, PyramidDownsampling downsampling = PyramidDownsampling::gaussian);

/// The ideal pixel of an observed one (ALG-undistort with the camera's coefficients). An undistortion
/// that does not converge is rejected naming q_observed_px and the camera's parameters it comes from.
/// spec: ALG-undistort
Vec2 ideal_pixel(const Camera& camera, const Vec2& q_observed_px);

/// The ideal (undistorted, ALG-undistort) pixel and the unit ray (ALG-pixel-ray) of every pixel centre of
/// the observed image, row-major: what a camera ray through each observed pixel is.
struct PixelGrid {
  std::vector<Vec2> q_ideal_px;
  std::vector<Vec3> ray_c;
};
PixelGrid pixel_grid(const Camera& camera);

/// Where a world point appears.
enum class ProjectionStatus { in_image, behind_camera, outside_image };

struct ImageProjection {
  ProjectionStatus status = ProjectionStatus::behind_camera;
  Vec3 p_c = Vec3::Zero();         ///< the point in c
  Vec2 q_ideal_px = Vec2::Zero();  ///< the ideal (distortion-free) pixel K·p_c/z_c; set unless behind_camera
  Vec2 q_px = Vec2::Zero();        ///< the observed (distorted) pixel; set unless behind_camera
};

/// A point of c: behind_camera for z_c ≤ 0; else the ideal pixel K·p_c/z_c (EQ-2.31), distorted
/// (ALG-distort), in_image when it lies in [−½, w − ½) × [−½, h − ½).
/// spec: ALG-image-projection
ImageProjection project_camera_frame_point(const Camera& camera, const Vec3& p_c);

/// A point of any frame f (o for world points, l for the calibration's laser points): p_c = T_c_from_f·p_f,
/// then project_camera_frame_point. A non-finite point is rejected as p_o, p_l, … after its frame.
/// spec: ALG-image-projection
template <typename From>
ImageProjection project_into_image(const Camera& camera, const Transform<frame::c, From>& T_c_from_f, const Vec3& p_f) {
  require_finite(p_f, From::point_name);
  return project_camera_frame_point(camera, T_c_from_f * p_f);
}

}  // namespace fovx
