// spec: EQ-2.40 … EQ-2.50, ERR-2.16, ERR-2.17, ERR-2.18
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include "fovx/edges/image_filters.hpp"
#include "support/geometry_generators.hpp"
#include "support/images.hpp"
#include "support/rejection.hpp"

using namespace fovx;
using fovx::test::rejected_argument;
using fovx::test::uniform;

namespace {

double max_difference(const cv::Mat& a, const cv::Mat& b) { return cv::norm(a, b, cv::NORM_INF); }

cv::Mat linear_ramp(int rows, int cols, double a, double b) {
  cv::Mat image(rows, cols, CV_64F);
  for (int v = 0; v < rows; ++v) {
    for (int u = 0; u < cols; ++u) image.at<double>(v, u) = a * u + b * v;
  }
  return image;
}

cv::Mat interior(const cv::Mat& m) { return m(cv::Rect(1, 1, m.cols - 2, m.rows - 2)); }

}  // namespace

TEST_CASE("central difference by hand", "[EQ-2.43][analytic]") {
  CHECK(central_difference({0, 1, 4, 9, 16}, 2) == 4.0);  // d(u²)/du = 2u, exact for a parabola
  CHECK(central_difference({5, 5, 5}, 1) == 0.0);
  CHECK(rejected_argument([] { central_difference({1, 2, 3}, 0); }) == "u");
}

TEST_CASE("the central difference is exact for quadratics and antisymmetric", "[EQ-2.43][property]") {
  rc::prop("f = a + bu + cu² gives b + 2cu; reversing f negates it", [] {
    const double a = *uniform(-10, 10), b = *uniform(-10, 10), c = *uniform(-10, 10);
    std::vector<double> f;
    for (int u = 0; u < 7; ++u) f.push_back(a + b * u + c * u * u);
    const int u = *rc::gen::inRange(1, 6);
    RC_ASSERT(std::abs(central_difference(f, u) - (b + 2 * c * u)) < 1e-11);
    const std::vector<double> reversed(f.rbegin(), f.rend());
    RC_ASSERT(std::abs(central_difference(reversed, 6 - u) + central_difference(f, u)) < 1e-11);
  });
}

TEST_CASE("the printed kernels, entry by entry", "[EQ-2.44][EQ-2.45][EQ-2.47][EQ-2.48][analytic]") {
  CHECK(max_difference(central_difference_kernel_x(), cv::Mat((cv::Mat_<double>(1, 3) << -0.5, 0, 0.5))) == 0);
  CHECK(max_difference(central_difference_kernel_y(), cv::Mat((cv::Mat_<double>(3, 1) << -0.5, 0, 0.5))) == 0);
  CHECK(max_difference(prewitt_kernel_y(), cv::Mat((cv::Mat_<double>(3, 3) << -1, -1, -1, 0, 0, 0, 1, 1, 1))) == 0);
  CHECK(max_difference(binomial_kernel_3x3() * 16, cv::Mat((cv::Mat_<double>(3, 3) << 1, 2, 1, 2, 4, 2, 1, 2, 1))) == 0);
  CHECK(max_difference(sobel_kernel_x(), cv::Mat((cv::Mat_<double>(3, 3) << -1, 0, 1, -2, 0, 2, -1, 0, 1))) == 0);
}

TEST_CASE("the kernels factor into smoothing and differencing", "[EQ-2.44][EQ-2.45][EQ-2.47][EQ-2.48][property]") {
  rc::prop("Sobel = [1 2 1]ᵀ·[−1 0 1], Prewitt = [1 1 1]ᵀ·[−1 0 1], binomial = [1 2 1]ᵀ[1 2 1]/16; transposes pair up", [] {
    const cv::Mat d = (cv::Mat_<double>(1, 3) << -1, 0, 1), smooth = (cv::Mat_<double>(3, 1) << 1, 2, 1),
                  box = (cv::Mat_<double>(3, 1) << 1, 1, 1);
    RC_ASSERT(max_difference(sobel_kernel_x(), smooth * d) == 0);
    RC_ASSERT(max_difference(prewitt_kernel_x(), box * d) == 0);
    RC_ASSERT(max_difference(binomial_kernel_3x3(), smooth * smooth.t() / 16) == 0);
    RC_ASSERT(max_difference(sobel_kernel_y(), sobel_kernel_x().t()) == 0);
    RC_ASSERT(max_difference(central_difference_kernel_y(), central_difference_kernel_x().t()) == 0);
    const cv::Mat image = grey_as_double(*fovx::test::random_grey_image(12));
    RC_ASSERT(max_difference(correlate(image, sobel_kernel_x()), correlate(correlate(image, 2 * central_difference_kernel_x()), smooth)) <
              1e-12);
  });
}

TEST_CASE("the Gaussian kernel by hand", "[EQ-2.46][ERR-2.17][analytic]") {
  const cv::Mat k = gaussian_kernel(1.0, 1);
  const double e1 = std::exp(-0.5), e2 = std::exp(-1.0), sum = 1 + 4 * e1 + 4 * e2;
  CHECK(k.at<double>(1, 1) == Approx(1 / sum).epsilon(1e-15));
  CHECK(k.at<double>(0, 1) == Approx(e1 / sum).epsilon(1e-15));
  CHECK(k.at<double>(0, 0) == Approx(e2 / sum).epsilon(1e-15));
  // The printed prefactor 1/(2πσ²) would make the 3×3 weights sum to 0.78, darkening the image.
  CHECK(sum / (2 * fovx::test::kPi) == Approx(0.7792).epsilon(1e-3));
  CHECK(rejected_argument([] { gaussian_kernel(0.0, 1); }) == "sigma_px");
}

TEST_CASE("a Gaussian narrower than a pixel is the unit impulse, down to the smallest σ", "[EQ-2.46][bad-input]") {
  // For σ ≤ 0.01 every weight but the centre's e^0 is at most e^(−1/(2σ²)) ≤ e^(−5000), below the
  // smallest double: the kernel is the impulse, also where 2σ² underflows (σ = 1e-200, 5e-324).
  for (const double sigma : {0.01, 1e-200, 5e-324}) {
    const cv::Mat k = gaussian_kernel(sigma, 2);
    CHECK(k.at<double>(2, 2) == 1.0);
    CHECK(cv::countNonZero(k) == 1);
  }
}

TEST_CASE("our Gaussian and Sobel equal OpenCV's", "[EQ-2.46][EQ-2.48][EQ-2.49][property]") {
  rc::prop("GaussianBlur within 1e-9 on float images; Sobel exact on integer images", [] {
    const cv::Mat grey = *fovx::test::random_grey_image(24);
    const cv::Mat image = grey_as_double(grey);
    const double sigma = *uniform(0.3, 3.0);
    const int radius = *rc::gen::inRange(1, 5);
    cv::Mat oracle;
    cv::GaussianBlur(image, oracle, cv::Size(2 * radius + 1, 2 * radius + 1), sigma, sigma);
    RC_ASSERT(max_difference(correlate(image, gaussian_kernel(sigma, radius)), oracle) < 1e-9);
    cv::Mat dx, dy;
    cv::Sobel(grey, dx, CV_64F, 1, 0, 3);
    cv::Sobel(grey, dy, CV_64F, 0, 1, 3);
    const ImageGradient g = image_gradient(grey, DerivativeOperator::sobel);
    RC_ASSERT(max_difference(g.du, dx) == 0.0);
    RC_ASSERT(max_difference(g.dv, dy) == 0.0);
    RC_ASSERT(std::abs(cv::sum(gaussian_kernel(sigma, radius))[0] - 1.0) < 1e-14);
  });
}

TEST_CASE("the binomial kernel is OpenCV's 3×3 Gaussian", "[EQ-2.47][property]") {
  rc::prop("correlate(I, H_G) = GaussianBlur(I, 3×3, σ = 0) within 1e-12 on float images", [] {
    const cv::Mat image = grey_as_double(*fovx::test::random_grey_image(20));
    cv::Mat oracle;
    cv::GaussianBlur(image, oracle, cv::Size(3, 3), 0, 0);
    RC_ASSERT(max_difference(correlate(image, binomial_kernel_3x3()), oracle) < 1e-12);
  });
}

TEST_CASE("derivatives of a linear ramp by hand, and correlation rather than convolution",
          "[EQ-2.40][EQ-2.41][EQ-2.49][ERR-2.16][analytic]") {
  const cv::Mat ramp = linear_ramp(6, 7, 3.0, 5.0);  // I = 3u + 5v
  const ImageGradient central = image_gradient(ramp, DerivativeOperator::central_difference);
  CHECK(central.du.at<double>(2, 3) == 3.0);
  CHECK(central.dv.at<double>(2, 3) == 5.0);
  const ImageGradient sobel = image_gradient(ramp, DerivativeOperator::sobel);
  CHECK(sobel.du.at<double>(2, 3) == 24.0);  // gain 8 = 2 (difference) · 4 (smoothing)
  CHECK(sobel.dv.at<double>(2, 3) == 40.0);
  const ImageGradient prewitt = image_gradient(ramp, DerivativeOperator::prewitt);
  CHECK(prewitt.du.at<double>(2, 3) == 18.0);
  // Convolution (the kernel flipped) would report the intensity falling to the right.
  cv::Mat flipped;
  cv::flip(sobel_kernel_x(), flipped, -1);
  CHECK(correlate(ramp, flipped).at<double>(2, 3) == -24.0);
  CHECK(rejected_argument([] { image_gradient(cv::Mat(), DerivativeOperator::sobel); }) == "image");
  CHECK(rejected_argument([] { image_gradient(cv::Mat(2, 2, CV_8UC2), DerivativeOperator::sobel); }) == "image");
}

TEST_CASE("each operator measures the slope of any linear image in the interior", "[EQ-2.40][EQ-2.41][EQ-2.49][property]") {
  rc::prop("D_x = gain·a, D_y = gain·b for I = au + bv (gain 1, 6, 8)", [] {
    const double a = *uniform(-20, 20), b = *uniform(-20, 20);
    const cv::Mat ramp = linear_ramp(*rc::gen::inRange(3, 12), *rc::gen::inRange(3, 12), a, b);
    for (auto [op, gain] :
         {std::pair{DerivativeOperator::central_difference, 1.0}, {DerivativeOperator::prewitt, 6.0}, {DerivativeOperator::sobel, 8.0}}) {
      const ImageGradient g = image_gradient(ramp, op);
      RC_ASSERT(max_difference(interior(g.du), cv::Mat(interior(g.du).size(), CV_64F, cv::Scalar(gain * a))) < 1e-9);
      RC_ASSERT(max_difference(interior(g.dv), cv::Mat(interior(g.dv).size(), CV_64F, cv::Scalar(gain * b))) < 1e-9);
    }
  });
}

TEST_CASE("magnitude and direction by hand", "[EQ-2.42][EQ-2.50][ERR-2.18][analytic]") {
  const ImageGradient g{(cv::Mat_<double>(1, 4) << 3, 0, -1, 0), (cv::Mat_<double>(1, 4) << 4, 2, 0, 0)};
  const cv::Mat m = gradient_magnitude(g), theta = gradient_direction(g);
  CHECK(m.at<double>(0, 0) == 5.0);
  CHECK(theta.at<double>(0, 1) == Approx(fovx::test::kPi / 2).epsilon(1e-15));
  CHECK(theta.at<double>(0, 2) == Approx(fovx::test::kPi).epsilon(1e-15));
  CHECK(theta.at<double>(0, 3) == 0.0);
}

TEST_CASE("the magnitude neither overflows for huge components nor underflows for tiny ones", "[EQ-2.42][analytic]") {
  const ImageGradient g{(cv::Mat_<double>(1, 3) << 1e200, 3e-200, 3e-320), (cv::Mat_<double>(1, 3) << 1e200, 4e-200, 4e-320)};
  const cv::Mat m = gradient_magnitude(g);
  // √2·1e200 and 5·1e-200 by hand; 3e-320 and 4e-320 are subnormal, their norm is 5e-320 to a subnormal's step.
  CHECK(m.at<double>(0, 0) == Approx(1.4142135623730951e200).epsilon(1e-15));
  CHECK(m.at<double>(0, 1) == Approx(5e-200).epsilon(1e-15));
  CHECK(std::abs(m.at<double>(0, 2) - 5e-320) <= 1e-323);
}

TEST_CASE("the magnitude scales with its components over the whole range of doubles", "[EQ-2.42][property]") {
  rc::prop("|s·g| = s·|g| for s = 2^k, k in [-1000, 1000)", [] {
    const double du = *rc::gen::inRange(-1000, 1000) / 7.0, dv = *rc::gen::inRange(-1000, 1000) / 3.0;
    const int k = *rc::gen::inRange(-1000, 1000);
    const double s = std::ldexp(1.0, k);
    const ImageGradient g{(cv::Mat_<double>(1, 1) << du), (cv::Mat_<double>(1, 1) << dv)};
    const ImageGradient scaled{(cv::Mat_<double>(1, 1) << du * s), (cv::Mat_<double>(1, 1) << dv * s)};
    const double m = gradient_magnitude(g).at<double>(0, 0), ms = gradient_magnitude(scaled).at<double>(0, 0);
    RC_ASSERT(std::abs(ms - s * m) <= 4e-16 * s * m);
  });
}

TEST_CASE("magnitude and direction reconstruct the gradient and match cv::magnitude", "[EQ-2.42][EQ-2.50][property]") {
  rc::prop("(|g| cos Θ, |g| sin Θ) = g; |g| = cv::magnitude within 1e-9", [] {
    const ImageGradient g = image_gradient(*fovx::test::random_grey_image(16), DerivativeOperator::sobel);
    const cv::Mat m = gradient_magnitude(g), theta = gradient_direction(g);
    cv::Mat oracle;
    cv::magnitude(g.du, g.dv, oracle);
    RC_ASSERT(max_difference(m, oracle) < 1e-9);
    for (int v = 0; v < m.rows; ++v) {
      for (int u = 0; u < m.cols; ++u) {
        RC_ASSERT(std::abs(m.at<double>(v, u) * std::cos(theta.at<double>(v, u)) - g.du.at<double>(v, u)) < 1e-9);
        RC_ASSERT(std::abs(m.at<double>(v, u) * std::sin(theta.at<double>(v, u)) - g.dv.at<double>(v, u)) < 1e-9);
        RC_ASSERT(theta.at<double>(v, u) > -fovx::test::kPi);
      }
    }
  });
}
