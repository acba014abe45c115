#include "fovx/edges/canny.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {
namespace {

const double kTan22_5 = std::tan(std::numbers::pi / 8);
const double kTan67_5 = std::tan(3 * std::numbers::pi / 8);

// The neighbour across the edge, ahead of the pixel: its offset in the gradient's sector. On the
// diagonals both neighbours must be strictly smaller, on the axes only the one behind (cv::Canny's ties).
struct AcrossEdge {
  int du = 0;
  int dv = 0;
  bool strict_ahead = false;
};

AcrossEdge across_edge(double du, double dv) {
  const double ax = std::abs(du), ay = std::abs(dv);
  if (ay <= kTan22_5 * ax) return {1, 0, false};
  if (ay >= kTan67_5 * ax) return {0, 1, false};
  return {(du * dv < 0) ? -1 : 1, 1, true};  // same signs: the gradient runs along the main diagonal
}

bool survives(double value, double behind, double ahead, bool strict_ahead) {
  return value > behind && (strict_ahead ? value > ahead : value >= ahead);
}

double magnitude_at(const cv::Mat& m, int v, int u) {
  if (v < 0 || u < 0 || v >= m.rows || u >= m.cols) return 0.0;
  return m.at<double>(v, u);
}

bool is_local_maximum(const cv::Mat& m, int v, int u, AcrossEdge a) {
  return survives(m.at<double>(v, u), magnitude_at(m, v - a.dv, u - a.du), magnitude_at(m, v + a.dv, u + a.du), a.strict_ahead);
}

// Rows and columns away from the border need no bounds check: the hot loop of the detector. It
// decides all four sectors for every pixel and keeps the one of the gradient's direction, without a
// branch on the pixels' values (a textured image makes those unpredictable); the result is
// across_edge's and survives' for every pixel.
void thin_interior_row(const cv::Mat& magnitude, const ImageGradient& gradient, int v, double* out) {
  const double* m = magnitude.ptr<double>(v);
  const double* above = magnitude.ptr<double>(v - 1);
  const double* below = magnitude.ptr<double>(v + 1);
  const double* du = gradient.du.ptr<double>(v);
  const double* dv = gradient.dv.ptr<double>(v);
  for (int u = 1; u + 1 < magnitude.cols; ++u) {
    const double value = m[u], ax = std::abs(du[u]), ay = std::abs(dv[u]);
    const bool along_rows = ay <= kTan22_5 * ax;
    const bool along_columns = !along_rows & (ay >= kTan67_5 * ax);
    const bool diagonal = !along_rows & !along_columns;
    const bool anti_diagonal = diagonal & (du[u] * dv[u] < 0);
    const bool main_diagonal = diagonal & !anti_diagonal;
    const bool kept_along_rows = (value > m[u - 1]) & (value >= m[u + 1]);
    const bool kept_along_columns = (value > above[u]) & (value >= below[u]);
    const bool kept_main_diagonal = (value > above[u - 1]) & (value > below[u + 1]);
    const bool kept_anti_diagonal = (value > above[u + 1]) & (value > below[u - 1]);
    const bool kept = (value > 0.0) & ((along_rows & kept_along_rows) | (along_columns & kept_along_columns) |
                                       (main_diagonal & kept_main_diagonal) | (anti_diagonal & kept_anti_diagonal));
    out[u] = kept ? value : 0.0;
  }
}

// As cv::checkRange(m, true, &bad, 0, DBL_MAX), which compares bit patterns: −0 and DBL_MAX fail as well.
bool is_admissible_magnitude(double x) { return !std::signbit(x) && x < std::numeric_limits<double>::max(); }

void require_admissible_magnitudes(const cv::Mat& thinned) {
  for (int v = 0; v < thinned.rows; ++v) {
    const double* h = thinned.ptr<double>(v);
    for (int u = 0; u < thinned.cols; ++u) {
      if (is_admissible_magnitude(h[u])) continue;
      throw InvalidArgument("thinned", "pixel (u " + std::to_string(u) + ", v " + std::to_string(v) + ") must be finite and >= 0 (got " +
                                           std::to_string(h[u]) + ")");
    }
  }
}

// The states of the hysteresis: below T_l (or no ridge), between T_l and T_h and not yet reached, an edge.
constexpr uchar kCandidate = 1;
constexpr uchar kEdge = 2;

// Each pixel's state in a frame one pixel wider than the image, whose border is never a candidate, so
// that the flood needs no bounds checks; and the strong pixels, as offsets from the image's origin.
struct HysteresisStates {
  cv::Mat padded;
  std::ptrdiff_t stride = 0;
  uchar* origin = nullptr;
  std::vector<std::ptrdiff_t> strong;
};

HysteresisStates hysteresis_states(const cv::Mat& h, const HysteresisThresholds& thresholds) {
  HysteresisStates s;
  s.padded = cv::Mat::zeros(h.rows + 2, h.cols + 2, CV_8U);
  s.stride = static_cast<std::ptrdiff_t>(s.padded.step1());
  s.origin = s.padded.ptr<uchar>(1) + 1;
  for (int v = 0; v < h.rows; ++v) {
    const double* row = h.ptr<double>(v);
    uchar* states = s.origin + v * s.stride;
    for (int u = 0; u < h.cols; ++u) {
      if (!(row[u] > 0.0)) continue;
      if (row[u] >= thresholds.high) {
        states[u] = kEdge;
        s.strong.push_back(v * s.stride + u);
      } else if (row[u] >= thresholds.low) {
        states[u] = kCandidate;
      }
    }
  }
  return s;
}

// Every candidate 8-connected through candidates to a strong pixel becomes an edge.
void flood_from_strong(HysteresisStates& s) {
  const std::ptrdiff_t w = s.stride;
  const std::ptrdiff_t neighbours[8] = {-w - 1, -w, -w + 1, -1, 1, w - 1, w, w + 1};
  std::vector<std::ptrdiff_t> stack = std::move(s.strong);
  while (!stack.empty()) {
    const std::ptrdiff_t p = stack.back();
    stack.pop_back();
    for (const std::ptrdiff_t n : neighbours) {
      if (s.origin[p + n] != kCandidate) continue;
      s.origin[p + n] = kEdge;
      stack.push_back(p + n);
    }
  }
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
    const auto thin_bounded = [&](int u) {
      if (m[u] > 0.0 && is_local_maximum(magnitude, v, u, across_edge(du[u], dv[u]))) out[u] = m[u];
    };
    if (v == 0 || v + 1 >= magnitude.rows) {
      for (int u = 0; u < magnitude.cols; ++u) thin_bounded(u);
      continue;
    }
    thin_bounded(0);
    thin_interior_row(magnitude, gradient, v, out);
    thin_bounded(magnitude.cols - 1);
  }
  return thinned;
}

cv::Mat hysteresis(const cv::Mat& thinned_magnitude, const HysteresisThresholds& thresholds) {
  if (thinned_magnitude.empty() || thinned_magnitude.type() != CV_64F) {
    throw InvalidArgument("thinned", "must be a non-empty CV_64F image");
  }
  // A magnitude is a norm: finite and ≥ 0. NaN would compare false everywhere and vanish silently.
  require_admissible_magnitudes(thinned_magnitude);
  require_non_negative(thresholds.low, "low");
  require_finite(thresholds.high, "high");
  if (thresholds.high < thresholds.low) throw InvalidArgument("high", "must not be below low");
  HysteresisStates states = hysteresis_states(thinned_magnitude, thresholds);
  flood_from_strong(states);
  cv::Mat edges;  // 255 where an edge, 0 elsewhere
  cv::compare(states.padded(cv::Rect(1, 1, thinned_magnitude.cols, thinned_magnitude.rows)), kEdge, edges, cv::CMP_EQ);
  return edges;
}

CannyStages canny_gradient_stages(const cv::Mat& image, const CannyOptions& options) {
  CannyStages stages;
  const cv::Mat grey = grey_as_double(image);
  // grey_as_double shares the pixels of a CV_64F input; the stages must not, so that one is copied.
  const bool shares_input = grey.data == image.data;
  stages.smoothed =
      options.smooth_binomial ? correlate(grey, binomial_kernel_3x3(), Border::replicate) : (shares_input ? grey.clone() : grey);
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
