#pragma once
// spec: ALG-preprocessing-chain, ALG-image-usability (spec/4.3-preprocessing.md) — the camera
// preprocessing of §4.3.1 / Fig. 4.7: equalisation, one pyramid level, bilateral filter, Canny with
// concavity-derived thresholds. The edge image has the pyramid level's (half) resolution.

#include <opencv2/core.hpp>

#include "fovx/edges/canny.hpp"
#include "fovx/edges/histogram_concavity.hpp"
#include "fovx/sensors/camera.hpp"

namespace fovx {

struct PreprocessingParameters {
  int bilateral_diameter_px = 5;        ///< cv::bilateralFilter d
  double bilateral_sigma_color = 50.0;  ///< grey levels
  double bilateral_sigma_space_px = 5.0;
  ThresholdHistogram histogram = ThresholdHistogram::gradient_magnitude;
  /// Stage 2: the Gaussian pyramid the text names, or the mean of four pixels it describes (ERR-4.2);
  /// the edge image's pixel grid follows (ALG-pyramid-camera).
  PyramidDownsampling pyramid = PyramidDownsampling::gaussian;
  ConcavityRule rule;
  CannyOptions canny;
  int dark_level = 5;                    ///< grey ≤ this counts as saturated black
  int bright_level = 250;                ///< grey ≥ this counts as saturated white
  double max_saturated_fraction = 0.95;  ///< above this share of saturated pixels the image is unusable
};

/// Whether an image can carry edges at all (§4.5.1: an over- or under-exposed image must be reported).
struct ImageUsability {
  bool usable = true;
  double saturated_fraction = 0.0;  ///< share of pixels at or beyond dark_level / bright_level
};

/// spec: ALG-image-usability
ImageUsability image_usability(const cv::Mat& grey8, const PreprocessingParameters& parameters = {});

/// Every stage of the chain, for inspection (Fig. 4.28) and for the fusion.
struct PreprocessingResult {
  ImageUsability usability;
  cv::Mat grey;       ///< CV_8U input as grey
  cv::Mat equalised;  ///< CV_8U, cv::equalizeHist
  cv::Mat pyramid;    ///< CV_8U, half size: cv::pyrDown, or the 2×2 means (ERR-4.2)
  cv::Mat filtered;   ///< CV_8U, cv::bilateralFilter
  CannyStages canny;  ///< ours, on filtered; canny.edges is the result (CV_8U 0/255)
  Histogram threshold_histogram;
  ConcavityThresholds thresholds;
};

/// The whole chain. Accepts CV_8U grey or 8-bit BGR; other depths or an empty image (or, for the mean
/// of four, one below 2×2 pixels) are an InvalidArgument naming image. An unusable image still runs through the chain; the caller decides.
/// spec: ALG-preprocessing-chain
PreprocessingResult preprocess_camera_image(const cv::Mat& image, const PreprocessingParameters& parameters = {});

/// The histogram the thresholds come from: the thinned gradient magnitudes of the ridge pixels (> 0),
/// or the grey levels of the filtered image (ERR-2.20). A ridge-free image gives the single bin {0}.
/// spec: ALG-preprocessing-chain
Histogram threshold_histogram(const CannyStages& stages, const cv::Mat& filtered, ThresholdHistogram which);

}  // namespace fovx
