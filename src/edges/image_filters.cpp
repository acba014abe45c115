#include "fovx/edges/image_filters.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <string>

#include "fovx/core/index.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {
namespace {

cv::Mat kernel_from(std::initializer_list<std::initializer_list<double>> rows) {
  cv::Mat k(static_cast<int>(rows.size()), static_cast<int>(rows.begin()->size()), CV_64F);
  int r = 0;
  for (const auto& row : rows) {
    int c = 0;
    for (double value : row) k.at<double>(r, c++) = value;
    ++r;
  }
  return k;
}

void require_same_size_gradient(const ImageGradient& g) {
  if (g.du.empty() || g.du.type() != CV_64F || g.dv.type() != CV_64F || g.du.size() != g.dv.size()) {
    throw InvalidArgument("gradient", "du and dv must be non-empty CV_64F images of one size");
  }
}

}  // namespace

cv::Mat grey_as_double(const cv::Mat& image, const char* argument) {
  if (image.empty()) throw InvalidArgument(argument, "is empty");
  cv::Mat grey = image;
  if (image.channels() == 3 && image.depth() == CV_8U) {
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  } else if (image.channels() != 1) {
    throw InvalidArgument(argument, "must have 1 channel (or 3 channels of 8 bit, BGR); it has " + std::to_string(image.channels()));
  }
  const int depth = grey.depth();
  if (depth != CV_8U && depth != CV_16U && depth != CV_32F && depth != CV_64F) {
    throw InvalidArgument(argument, "must be 8- or 16-bit unsigned, or 32- or 64-bit float");
  }
  if ((depth == CV_32F || depth == CV_64F) && !cv::checkRange(grey)) {
    throw InvalidArgument(argument, "holds non-finite values");
  }
  if (depth == CV_64F) return grey;  // cv::Mat shares its data; callers never write into it
  cv::Mat out;
  grey.convertTo(out, CV_64F);
  return out;
}

cv::Mat correlate(const cv::Mat& image, const cv::Mat& kernel, Border border) {
  if (image.empty() || image.type() != CV_64F) throw InvalidArgument("image", "must be a non-empty CV_64F image");
  if (kernel.type() != CV_64F || kernel.rows % 2 == 0 || kernel.cols % 2 == 0) {
    throw InvalidArgument("kernel", "must be CV_64F with odd width and height");
  }
  const int ry = kernel.rows / 2, rx = kernel.cols / 2;
  // Padding once keeps the border rule out of the inner loop.
  cv::Mat padded;
  cv::copyMakeBorder(image, padded, ry, ry, rx, rx, border == Border::replicate ? cv::BORDER_REPLICATE : cv::BORDER_REFLECT_101);
  cv::Mat out = cv::Mat::zeros(image.size(), CV_64F);
  for (int j = 0; j < kernel.rows; ++j) {
    for (int i = 0; i < kernel.cols; ++i) {
      const double weight = kernel.at<double>(j, i);
      if (weight == 0.0) continue;
      for (int v = 0; v < image.rows; ++v) {
        const double* source = padded.ptr<double>(v + j) + i;
        double* target = out.ptr<double>(v);
        for (int u = 0; u < image.cols; ++u) target[u] += weight * source[u];
      }
    }
  }
  return out;
}

double central_difference(const std::vector<double>& f, int u) {
  if (u <= 0 || u + 1 >= static_cast<int>(f.size())) {
    throw InvalidArgument("u", "needs both neighbours: 0 < u < " + std::to_string(f.size()) + " - 1");
  }
  require_finite(f[to_index(u - 1)], "f");
  require_finite(f[to_index(u + 1)], "f");
  return 0.5 * (f[to_index(u + 1)] - f[to_index(u - 1)]);
}

cv::Mat central_difference_kernel_x() { return kernel_from({{-0.5, 0.0, 0.5}}); }
cv::Mat central_difference_kernel_y() { return kernel_from({{-0.5}, {0.0}, {0.5}}); }
cv::Mat prewitt_kernel_x() { return kernel_from({{-1, 0, 1}, {-1, 0, 1}, {-1, 0, 1}}); }
cv::Mat prewitt_kernel_y() { return kernel_from({{-1, -1, -1}, {0, 0, 0}, {1, 1, 1}}); }
cv::Mat binomial_kernel_3x3() { return kernel_from({{1, 2, 1}, {2, 4, 2}, {1, 2, 1}}) / 16.0; }
cv::Mat sobel_kernel_x() { return kernel_from({{-1, 0, 1}, {-2, 0, 2}, {-1, 0, 1}}); }
cv::Mat sobel_kernel_y() { return kernel_from({{-1, -2, -1}, {0, 0, 0}, {1, 2, 1}}); }

cv::Mat gaussian_kernel(double sigma_px, int radius_px) {
  require_positive(sigma_px, "sigma_px");
  if (radius_px < 0 || radius_px > 100) throw InvalidArgument("radius_px", "must lie in [0, 100]");
  const int n = 2 * radius_px + 1;
  cv::Mat k(n, n, CV_64F);
  for (int m = -radius_px; m <= radius_px; ++m) {
    for (int c = -radius_px; c <= radius_px; ++c) {
      // The centre's weight is e^0 = 1 for every σ; computed, it would be 0/0 where 2σ² underflows.
      const int r2 = m * m + c * c;
      k.at<double>(m + radius_px, c + radius_px) = r2 == 0 ? 1.0 : std::exp(-r2 / (2.0 * sigma_px * sigma_px));
    }
  }
  return k / cv::sum(k)[0];
}

ImageGradient image_gradient(const cv::Mat& image, DerivativeOperator op, Border border) {
  const cv::Mat grey = grey_as_double(image);
  switch (op) {
    case DerivativeOperator::central_difference:
      return {correlate(grey, central_difference_kernel_x(), border), correlate(grey, central_difference_kernel_y(), border)};
    case DerivativeOperator::prewitt: return {correlate(grey, prewitt_kernel_x(), border), correlate(grey, prewitt_kernel_y(), border)};
    case DerivativeOperator::sobel: break;
  }
  return {correlate(grey, sobel_kernel_x(), border), correlate(grey, sobel_kernel_y(), border)};
}

namespace {

// √(du² + dv²) where the squares neither overflow nor underflow (as fast as before and bit for bit the
// same there), hypot where they would: the L2 norm of EQ-2.42 over all finite doubles.
double l2_norm(double du, double dv) {
  const double squares = du * du + dv * dv;
  if (squares >= std::numeric_limits<double>::min() && squares <= std::numeric_limits<double>::max()) return std::sqrt(squares);
  return std::hypot(du, dv);
}

}  // namespace

cv::Mat gradient_magnitude(const ImageGradient& gradient) {
  require_same_size_gradient(gradient);
  cv::Mat out(gradient.du.size(), CV_64F);
  for (int v = 0; v < out.rows; ++v) {
    const double* du = gradient.du.ptr<double>(v);
    const double* dv = gradient.dv.ptr<double>(v);
    double* m = out.ptr<double>(v);
    for (int u = 0; u < out.cols; ++u) m[u] = l2_norm(du[u], dv[u]);
  }
  return out;
}

cv::Mat gradient_direction(const ImageGradient& gradient) {
  require_same_size_gradient(gradient);
  cv::Mat out(gradient.du.size(), CV_64F);
  for (int v = 0; v < out.rows; ++v) {
    for (int u = 0; u < out.cols; ++u) {
      const double du = gradient.du.at<double>(v, u), dv = gradient.dv.at<double>(v, u);
      const double angle = du == 0.0 && dv == 0.0 ? 0.0 : std::atan2(dv, du);
      out.at<double>(v, u) = angle == -std::numbers::pi ? std::numbers::pi : angle;
    }
  }
  return out;
}

}  // namespace fovx
