#include "fovx/edges/preprocessing.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {
namespace {

cv::Mat grey8_of(const cv::Mat& image) {
  if (image.empty()) throw InvalidArgument("image", "is empty");
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    throw InvalidArgument("image", "must be 8-bit grey or 8-bit BGR");
  }
  if (image.channels() == 1) return image.clone();
  cv::Mat grey;
  cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  return grey;
}

}  // namespace

ImageUsability image_usability(const cv::Mat& grey8, const PreprocessingParameters& p) {
  if (grey8.empty() || grey8.type() != CV_8U) throw InvalidArgument("grey8", "must be a non-empty CV_8U image");
  require_in_range(p.max_saturated_fraction, 0.0, 1.0, "max_saturated_fraction");
  const int saturated = cv::countNonZero(grey8 <= p.dark_level) + cv::countNonZero(grey8 >= p.bright_level);
  ImageUsability u;
  u.saturated_fraction = static_cast<double>(saturated) / static_cast<double>(grey8.total());
  u.usable = u.saturated_fraction <= p.max_saturated_fraction;
  return u;
}

Histogram threshold_histogram(const CannyStages& stages, const cv::Mat& filtered, ThresholdHistogram which) {
  if (which == ThresholdHistogram::grey_level) return unit_bin_histogram(filtered);
  if (stages.thinned.type() != CV_64F) throw InvalidArgument("stages.thinned", "must be CV_64F");
  Histogram h(1, 0.0);
  for (int v = 0; v < stages.thinned.rows; ++v) {
    const double* row = stages.thinned.ptr<double>(v);
    for (int u = 0; u < stages.thinned.cols; ++u) {
      const double m = row[u];
      if (m <= 0.0) continue;
      if (!std::isfinite(m))
        throw InvalidArgument("stages.thinned", "pixel (u " + std::to_string(u) + ", v " + std::to_string(v) + ") must be finite");
      const auto bin = static_cast<std::size_t>(std::floor(m));
      if (bin >= h.size()) h.resize(bin + 1, 0.0);
      h[bin] += 1.0;
    }
  }
  if (h.size() == 1 && h[0] == 0.0) h[0] = 1.0;  // no ridge at all: the single bin {0}
  return h;
}

// Stage 2. The mean of four: the 2×2 blocks of the even-sized top-left part (a last odd row or column has
// no block), rounded to nearest with halves up, as cv::resize's INTER_AREA does for an exact halving.
cv::Mat half_resolution(const cv::Mat& image, PyramidDownsampling downsampling) {
  cv::Mat half;
  if (downsampling == PyramidDownsampling::gaussian) {
    cv::pyrDown(image, half);
    return half;
  }
  if (image.cols < 2 || image.rows < 2) throw InvalidArgument("image", "needs at least 2×2 pixels for the mean of four");
  const cv::Rect even(0, 0, image.cols / 2 * 2, image.rows / 2 * 2);
  cv::resize(image(even), half, cv::Size(even.width / 2, even.height / 2), 0, 0, cv::INTER_AREA);
  return half;
}

PreprocessingResult preprocess_camera_image(const cv::Mat& image, const PreprocessingParameters& p) {
  PreprocessingResult r;
  r.grey = grey8_of(image);
  r.usability = image_usability(r.grey, p);
  cv::equalizeHist(r.grey, r.equalised);
  r.pyramid = half_resolution(r.equalised, p.pyramid);
  cv::bilateralFilter(r.pyramid, r.filtered, p.bilateral_diameter_px, p.bilateral_sigma_color, p.bilateral_sigma_space_px);
  r.canny = canny_gradient_stages(r.filtered, p.canny);
  r.threshold_histogram = threshold_histogram(r.canny, r.filtered, p.histogram);
  r.thresholds = concavity_thresholds(r.threshold_histogram, p.rule);
  r.canny.edges = hysteresis(r.canny.thinned, HysteresisThresholds{r.thresholds.low, r.thresholds.high});
  return r;
}

}  // namespace fovx
