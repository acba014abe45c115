#pragma once
// spec: ALG-target-image-corners (spec/3.1-calibration.md) — the corners a (apex), b, c of the black
// triangle inside its white border in one camera image (§3.1.4), in the ideal (undistorted) image.

#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "fovx/calibration/line_features.hpp"
#include "fovx/sensors/distortion.hpp"

namespace fovx {

struct ImageCorners {
  Vec2 a_px = Vec2::Zero();  ///< apex: the topmost corner
  Vec2 b_px = Vec2::Zero();  ///< the left base corner
  Vec2 c_px = Vec2::Zero();  ///< the right base corner
  double area_px2 = 0.0;
};

struct CornerSearch {
  double min_area_px2 = 800.0;         ///< smaller dark triangles are not the target
  double min_fill = 0.9;               ///< contour area / triangle area
  double border_probe_px = 3.0;        ///< the white border is sampled this far outside each side
  int subpixel_window_px = 3;          ///< cv::cornerSubPix half window (larger ones reach the border's outer edges)
  double min_corner_angle_deg = 15.0;  ///< a sharper triangle is the target seen nearly edge-on: a degenerate view
};

/// The corners of the largest dark triangle with a bright surround in a CV_8UC1 image, refined to
/// subpixel (cv::cornerSubPix) and undistorted (ALG-undistort with the image's distortion about the
/// principal point). nullopt with the reason in why_not, also when the triangle's smallest angle is
/// below min_corner_angle_deg. The labels are the upright camera's first guess (apex above the base);
/// ALG-leg-pairing decides from the data.
/// spec: ALG-target-image-corners
std::optional<ImageCorners> image_target_corners(const cv::Mat& grey, const DistortionCoefficients& distortion,
                                                 const Vec2& principal_point_px, const CornerSearch& search, std::string& why_not);

}  // namespace fovx
