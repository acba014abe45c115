#pragma once
// spec: ALG-non-maximum-suppression, EQ-2.51, ALG-canny (spec/2.4-segmentation.md)

#include <opencv2/core.hpp>

#include "fovx/edges/image_filters.hpp"

namespace fovx {

/// The magnitude where it is a local maximum across the edge, 0 elsewhere (CV_64F). The gradient
/// direction is quantised into four sectors at ±22.5° and ±67.5°; a pixel survives when its magnitude is
/// larger than the neighbour behind it and not smaller than the one in front (both strictly larger
/// on the diagonals), as cv::Canny decides ties. Outside the image the magnitude counts as 0.
/// spec: ALG-non-maximum-suppression
cv::Mat non_maximum_suppression(const ImageGradient& gradient, const cv::Mat& magnitude);

/// The two thresholds of the hysteresis, T_l ≤ T_h.
struct HysteresisThresholds {
  double low = 0.0;
  double high = 0.0;
};

/// Eq. 2.51 as meant (ERR-2.19): a pixel is an edge when h ≥ T_h, or when T_l ≤ h < T_h and it is
/// 8-connected through such pixels to one with h ≥ T_h. Returns CV_8U with 255 for edges, 0 elsewhere.
/// spec: EQ-2.51
cv::Mat hysteresis(const cv::Mat& thinned_magnitude, const HysteresisThresholds& thresholds);

/// Options of the detector.
struct CannyOptions {
  bool smooth_binomial = true;  ///< stage 1: the 3×3 binomial of eq. 2.47 before differentiation
};

/// The stages of the detector, each kept for inspection.
struct CannyStages {
  cv::Mat smoothed;        ///< CV_64F
  ImageGradient gradient;  ///< Sobel, replicated border (as cv::Canny)
  cv::Mat magnitude;       ///< CV_64F, L2
  cv::Mat thinned;         ///< CV_64F, after non-maximum suppression
  cv::Mat edges;           ///< CV_8U, 0/255
};

/// The stages before the hysteresis: (smoothing), Sobel gradient, L2 magnitude, non-maximum suppression;
/// edges is left empty. The thresholds may then be chosen from the thinned magnitudes.
/// spec: ALG-canny
CannyStages canny_gradient_stages(const cv::Mat& image, const CannyOptions& options = {});

/// The Canny detector of §2.4.2: canny_gradient_stages, then the hysteresis with the given thresholds.
/// spec: ALG-canny
CannyStages canny(const cv::Mat& image, const HysteresisThresholds& thresholds, const CannyOptions& options = {});

}  // namespace fovx
