#include "edges/canny.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/invalid_argument.hpp"
#include "core/require.hpp"

namespace fovx {
namespace {

double magnitude_at(const cv::Mat& m, int v, int u) {
  if (v < 0 || u < 0 || v >= m.rows || u >= m.cols) return 0.0;
  return m.at<double>(v, u);
}

bool is_local_maximum(const cv::Mat& m, int v, int u, double du, double dv) {
  const double value = m.at<double>(v, u);
  const double ax = std::abs(du), ay = std::abs(dv);
  static const double tan_22_5 = std::tan(std::numbers::pi / 8), tan_67_5 = std::tan(3 * std::numbers::pi / 8);
  if (ay <= tan_22_5 * ax) return value > magnitude_at(m, v, u - 1) && value >= magnitude_at(m, v, u + 1);
  if (ay >= tan_67_5 * ax) return value > magnitude_at(m, v - 1, u) && value >= magnitude_at(m, v + 1, u);
  const int s = (du * dv < 0) ? -1 : 1;  // same signs: the gradient runs along the main diagonal
  return value > magnitude_at(m, v - 1, u - s) && value > magnitude_at(m, v + 1, u + s);
}

}  // namespace

cv::Mat non_maximum_suppression(const ImageGradient& gradient, const cv::Mat& magnitude) {
  if (magnitude.type() != CV_64F || magnitude.size() != gradient.du.size() || magnitude.size() != gradient.dv.size()) {
    throw InvalidArgument("magnitude", "must be CV_64F and of the gradient's size");
  }
  cv::Mat thinned = cv::Mat::zeros(magnitude.size(), CV_64F);
  for (int v = 0; v < magnitude.rows; ++v) {
    const double* m = magnitude.ptr<double>(v);
    const double* du = gradient.du.ptr<double>(v);
    const double* dv = gradient.dv.ptr<double>(v);
    double* out = thinned.ptr<double>(v);
    for (int u = 0; u < magnitude.cols; ++u) {
      if (m[u] > 0.0 && is_local_maximum(magnitude, v, u, du[u], dv[u])) out[u] = m[u];
    }
  }
  return thinned;
}

cv::Mat hysteresis(const cv::Mat& thinned_magnitude, const HysteresisThresholds& thresholds) {
  if (thinned_magnitude.empty() || thinned_magnitude.type() != CV_64F) {
    throw InvalidArgument("thinned", "must be a non-empty CV_64F image");
  }
  // A magnitude is a norm: finite and ≥ 0. NaN would compare false everywhere and vanish silently.
  cv::Point bad;
  if (!cv::checkRange(thinned_magnitude, true, &bad, 0.0, std::numeric_limits<double>::max())) {
    throw InvalidArgument("thinned", "pixel (u " + std::to_string(bad.x) + ", v " + std::to_string(bad.y) + ") must be finite and >= 0 (got " +
                                         std::to_string(thinned_magnitude.at<double>(bad)) + ")");
  }
  require_non_negative(thresholds.low, "low");
  require_finite(thresholds.high, "high");
  if (thresholds.high < thresholds.low) throw InvalidArgument("high", "must not be below low");
  const cv::Mat& h = thinned_magnitude;
  cv::Mat edges = cv::Mat::zeros(h.size(), CV_8U);
  std::vector<cv::Point> stack;
  for (int v = 0; v < h.rows; ++v) {
    for (int u = 0; u < h.cols; ++u) {
      if (h.at<double>(v, u) >= thresholds.high && h.at<double>(v, u) > 0.0) {
        edges.at<uchar>(v, u) = 255;
        stack.emplace_back(u, v);
      }
    }
  }
  while (!stack.empty()) {
    const cv::Point p = stack.back();
    stack.pop_back();
    for (int dv = -1; dv <= 1; ++dv) {
      for (int du = -1; du <= 1; ++du) {
        const int u = p.x + du, v = p.y + dv;
        if (u < 0 || v < 0 || u >= h.cols || v >= h.rows || edges.at<uchar>(v, u) != 0) continue;
        if (h.at<double>(v, u) >= thresholds.low && h.at<double>(v, u) > 0.0) {
          edges.at<uchar>(v, u) = 255;
          stack.emplace_back(u, v);
        }
      }
    }
  }
  return edges;
}

CannyStages canny_gradient_stages(const cv::Mat& image, const CannyOptions& options) {
  CannyStages stages;
  const cv::Mat grey = grey_as_double(image);
  // grey_as_double shares the pixels of a CV_64F input; the stages must not, so that one is copied.
  const bool shares_input = grey.data == image.data;
  stages.smoothed = options.smooth_binomial ? correlate(grey, binomial_kernel_3x3(), Border::replicate)
                                            : (shares_input ? grey.clone() : grey);
  stages.gradient = image_gradient(stages.smoothed, DerivativeOperator::sobel, Border::replicate);
  stages.magnitude = gradient_magnitude(stages.gradient);
  // Finite grey values near ±1.8e308 overflow in the smoothing and Sobel sums: named as the image's.
  cv::Point bad;
  if (!cv::checkRange(stages.magnitude, true, &bad)) {
    throw InvalidArgument("image", "its gradient magnitude overflows at pixel (u " + std::to_string(bad.x) + ", v " +
                                       std::to_string(bad.y) + "): its finite values are too large for the operator's sums");
  }
  stages.thinned = non_maximum_suppression(stages.gradient, stages.magnitude);
  return stages;
}

CannyStages canny(const cv::Mat& image, const HysteresisThresholds& thresholds, const CannyOptions& options) {
  CannyStages stages = canny_gradient_stages(image, options);
  stages.edges = hysteresis(stages.thinned, thresholds);
  return stages;
}

}  // namespace fovx
