#pragma once
// spec: EQ-2.40 … EQ-2.50 (spec/2.4-segmentation.md) — derivative and smoothing kernels, filter
// responses, gradient magnitude and direction. Images are cv::Mat; results are CV_64F.
// Kernels are applied by correlation (as OpenCV's filter2D does), not by convolution (ERR-2.16).

#include <opencv2/core.hpp>
#include <vector>

namespace fovx {

/// How a filter reads outside the image.
enum class Border {
  reflect101,  ///< gfedcb|abcdefgh|gfedcba — OpenCV's BORDER_DEFAULT
  replicate,   ///< aaaaaa|abcdefgh|hhhhhhh — what cv::Canny uses for its derivatives
};

/// One grey channel as CV_64F. Accepts CV_8U, CV_16U, CV_32F and CV_64F with one channel, and
/// 3-channel CV_8U (BGR, converted with OpenCV's luminance weights); anything else, or an empty
/// image, is an InvalidArgument naming argument.
cv::Mat grey_as_double(const cv::Mat& image, const char* argument = "image");

/// Correlation of a CV_64F image with a CV_64F kernel of odd size, anchored at the kernel centre.
cv::Mat correlate(const cv::Mat& image, const cv::Mat& kernel, Border border = Border::reflect101);

/// (f(u+1) − f(u−1))/2 of a 1D signal at 0 < u < n−1.
/// spec: EQ-2.43
double central_difference(const std::vector<double>& f, int u);

/// H_x = 0.5·[−1 0 1] (1×3) and H_y = H_xᵀ (3×1).
/// spec: EQ-2.44
cv::Mat central_difference_kernel_x();
/// spec: EQ-2.44
cv::Mat central_difference_kernel_y();
/// The Prewitt kernels of eq. 2.45.
/// spec: EQ-2.45
cv::Mat prewitt_kernel_x();
/// spec: EQ-2.45
cv::Mat prewitt_kernel_y();
/// The Gaussian g_mn = e^(−(m²+n²)/(2σ²)) on (2·radius+1)² cells, normalised to sum 1 (ERR-2.17).
/// spec: EQ-2.46
cv::Mat gaussian_kernel(double sigma_px, int radius_px);
/// The 3×3 binomial kernel [1 2 1; 2 4 2; 1 2 1]/16.
/// spec: EQ-2.47
cv::Mat binomial_kernel_3x3();
/// The Sobel kernels of eq. 2.48.
/// spec: EQ-2.48
cv::Mat sobel_kernel_x();
/// spec: EQ-2.48
cv::Mat sobel_kernel_y();

/// A derivative operator: the pair (H_x, H_y) of eq. 2.44, 2.45 or 2.48.
enum class DerivativeOperator { central_difference, prewitt, sobel };

/// The filter responses D_x = H_x ⋆ I and D_y = H_y ⋆ I: the partial derivatives ∂I/∂u, ∂I/∂v.
struct ImageGradient {
  cv::Mat du;  ///< CV_64F, along u (to the right)
  cv::Mat dv;  ///< CV_64F, along v (down)
};
/// spec: EQ-2.40, EQ-2.41, EQ-2.49
ImageGradient image_gradient(const cv::Mat& image, DerivativeOperator op, Border border = Border::reflect101);

/// |∇I| = √(D_x² + D_y²) per pixel (the L2 norm of eqs. 2.42 and 2.49).
/// spec: EQ-2.42
cv::Mat gradient_magnitude(const ImageGradient& gradient);

/// Θ = atan2(D_y, D_x) per pixel, in (−π, π]; 0 where both are 0 (ERR-2.18).
/// spec: EQ-2.50
cv::Mat gradient_direction(const ImageGradient& gradient);

}  // namespace fovx
