// spec: ALG-non-maximum-suppression, EQ-2.51, ALG-canny, ERR-2.19
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "fovx/edges/canny.hpp"
#include "fovx/edges/histogram_concavity.hpp"
#include "fovx/edges/preprocessing.hpp"
#include "support/geometry_generators.hpp"
#include "support/images.hpp"
#include "support/rejection.hpp"

using namespace fovx;
using fovx::test::intersection_over_union;
using fovx::test::rejected_argument;

namespace {

cv::Mat vertical_step(int rows, int cols, int at_u) {
  cv::Mat image(rows, cols, CV_8U, cv::Scalar(20));
  image(cv::Rect(at_u, 0, cols - at_u, rows)).setTo(200);
  return image;
}

// Thresholds as the chain picks them, for an 8-bit image without smoothing.
HysteresisThresholds automatic_thresholds(const cv::Mat& grey) {
  const CannyStages stages = canny_gradient_stages(grey, CannyOptions{false});
  const ConcavityThresholds t = concavity_thresholds(threshold_histogram(stages, grey, ThresholdHistogram::gradient_magnitude));
  return {t.low, t.high};
}

// cv::Canny counts a magnitude as strong when it exceeds T_h, eq. 2.51 when it reaches it; with integer
// magnitudes ties are common, so ours runs with the next larger doubles, which is cv::Canny's rule.
double iou_with_opencv(const cv::Mat& grey, const HysteresisThresholds& t) {
  cv::Mat oracle;
  cv::Canny(grey, oracle, t.low, t.high, 3, true);
  const HysteresisThresholds strict{std::nextafter(t.low, INFINITY), std::nextafter(t.high, INFINITY)};
  return intersection_over_union(canny(grey, strict, CannyOptions{false}).edges, oracle);
}

}  // namespace

TEST_CASE("non-maximum suppression thins a blurred step to one column", "[ALG-non-maximum-suppression][analytic]") {
  cv::Mat blurred;
  cv::GaussianBlur(vertical_step(9, 12, 6), blurred, cv::Size(5, 5), 1.5);
  const CannyStages s = canny_gradient_stages(blurred, CannyOptions{false});
  for (int v = 0; v < 9; ++v) {
    int survivors = 0;
    for (int u = 0; u < 12; ++u) survivors += s.thinned.at<double>(v, u) > 0;
    CHECK(survivors == 1);
  }
  CHECK(rejected_argument([&] { non_maximum_suppression(s.gradient, cv::Mat(2, 2, CV_64F)); }) == "magnitude");
}

TEST_CASE("non-maximum suppression keeps only local maxima along the gradient", "[ALG-non-maximum-suppression][property]") {
  rc::prop("thinned ⊆ magnitude; a survivor is not below either neighbour across the edge", [] {
    const CannyStages s = canny_gradient_stages(*fovx::test::random_grey_image(16), CannyOptions{false});
    for (int v = 0; v < s.thinned.rows; ++v) {
      for (int u = 0; u < s.thinned.cols; ++u) {
        const double t = s.thinned.at<double>(v, u), m = s.magnitude.at<double>(v, u);
        RC_ASSERT(t == 0.0 || t == m);
        if (t == 0.0) continue;
        // The gradient direction rounded to the nearest multiple of 45°, i.e. sector borders at 22.5° + k·45°.
        const double angle = std::atan2(s.gradient.dv.at<double>(v, u), s.gradient.du.at<double>(v, u));
        const double sector = std::round(angle / (fovx::test::kPi / 4)) * (fovx::test::kPi / 4);
        const int du = static_cast<int>(std::lround(std::cos(sector))), dv = static_cast<int>(std::lround(std::sin(sector)));
        for (int side : {-1, 1}) {
          const int nu = u + side * du, nv = v + side * dv;
          if (nu >= 0 && nv >= 0 && nu < s.magnitude.cols && nv < s.magnitude.rows) {
            RC_ASSERT(m >= s.magnitude.at<double>(nv, nu) - 1e-9);
          }
        }
      }
    }
  });
}

TEST_CASE("non-maximum suppression keeps exactly the pixels above both neighbours across the edge",
          "[ALG-non-maximum-suppression][property]") {
  rc::prop(
      "for every pixel, borders included: kept ⇔ m > 0, above the neighbour before it in raster order, not below the one after it (above "
      "it on a diagonal)",
      [] {
        // Random pixels, or blocks of a few grey levels: straight steps give equal magnitudes side by side,
        // the ties where the rule is subtle.
        const int side = *rc::gen::inRange(3, 24), block = *rc::gen::element(1, 3, 4);
        cv::Mat image;
        cv::resize(*fovx::test::random_grey_image(side) / 64 * 64, image, cv::Size(), block, block, cv::INTER_NEAREST);
        const CannyStages s = canny_gradient_stages(image, CannyOptions{*rc::gen::arbitrary<bool>()});
        const auto magnitude_at = [&](int v, int u) {  // outside the image the magnitude counts as 0
          return (v < 0 || u < 0 || v >= s.magnitude.rows || u >= s.magnitude.cols) ? 0.0 : s.magnitude.at<double>(v, u);
        };
        for (int v = 0; v < s.thinned.rows; ++v) {
          for (int u = 0; u < s.thinned.cols; ++u) {
            const double m = s.magnitude.at<double>(v, u);
            // The gradient direction rounded to the nearest multiple of 45°, as a step (du, dv) that points
            // forward in raster order: dv > 0, or dv = 0 and du > 0.
            const double angle = std::atan2(s.gradient.dv.at<double>(v, u), s.gradient.du.at<double>(v, u));
            const double sector = std::round(angle / (fovx::test::kPi / 4)) * (fovx::test::kPi / 4);
            int du = static_cast<int>(std::lround(std::cos(sector))), dv = static_cast<int>(std::lround(std::sin(sector)));
            if (dv < 0 || (dv == 0 && du < 0)) du = -du, dv = -dv;
            const double before = magnitude_at(v - dv, u - du), after = magnitude_at(v + dv, u + du);
            const bool diagonal = du != 0 && dv != 0;
            const bool kept = m > 0.0 && m > before && (diagonal ? m > after : m >= after);
            RC_ASSERT(s.thinned.at<double>(v, u) == (kept ? m : 0.0));
          }
        }
      });
}

TEST_CASE("hysteresis by hand: weak pixels survive only when connected to a strong one", "[EQ-2.51][ERR-2.19][analytic]") {
  const cv::Mat h = (cv::Mat_<double>(2, 6) << 10, 5, 5, 20, 3, 0, 0, 0, 0, 0, 0, 9);
  const cv::Mat edges = hysteresis(h, {4, 15});
  const cv::Mat expected = (cv::Mat_<uchar>(2, 6) << 255, 255, 255, 255, 0, 0, 0, 0, 0, 0, 0, 0);
  CHECK(cv::norm(edges, expected, cv::NORM_INF) == 0);
  // T_h itself counts as strong and T_l as weak (the print's "T_l ≥ h < T_h" cannot be meant).
  CHECK(hysteresis((cv::Mat_<double>(1, 2) << 15, 4), {4, 15}).at<uchar>(0, 1) == 255);
  CHECK(rejected_argument([&] { hysteresis(h, {10, 5}); }) == "high");
  // A thinned magnitude is a norm: NaN, infinite or negative pixels are refused, not read as "no edge".
  for (const double bad : {std::nan(""), -1.0, std::numeric_limits<double>::infinity()}) {
    const cv::Mat with_bad = (cv::Mat_<double>(1, 3) << 20, bad, 5);
    CHECK(rejected_argument([&] { hysteresis(with_bad, {4, 15}); }) == "thinned");
  }
}

TEST_CASE("hysteresis keeps every strong pixel, never a sub-threshold one, and grows with a lower T_l", "[EQ-2.51][property]") {
  rc::prop("h ≥ T_h ⇒ edge; edge ⇒ h ≥ T_l; edges(T_l) ⊇ edges(T_l') for T_l ≤ T_l'", [] {
    const cv::Mat image = *fovx::test::random_grey_image(16);
    cv::Mat h;
    image.convertTo(h, CV_64F);
    const double high = *fovx::test::uniform(1, 255), low = *fovx::test::uniform(0, 1) * high;
    const double lower = *fovx::test::uniform(0, 1) * low;
    const cv::Mat edges = hysteresis(h, {low, high}), more = hysteresis(h, {lower, high});
    for (int v = 0; v < h.rows; ++v) {
      for (int u = 0; u < h.cols; ++u) {
        const double value = h.at<double>(v, u);
        if (value >= high && value > 0) RC_ASSERT(edges.at<uchar>(v, u) == 255);
        if (edges.at<uchar>(v, u)) {
          RC_ASSERT(value >= low);
          RC_ASSERT(more.at<uchar>(v, u) == 255);
        }
      }
    }
  });
}

TEST_CASE(
    "hysteresis keeps exactly the 8-connected components of weak pixels that hold a strong one, as cv::connectedComponents finds them",
    "[EQ-2.51][property]") {
  rc::prop("edges = ⋃ {components of h ≥ T_l, h > 0 with some h ≥ T_h}", [] {
    cv::Mat h;
    (*fovx::test::random_grey_image(*rc::gen::inRange(1, 30))).convertTo(h, CV_64F);
    const double high = *fovx::test::uniform(1, 255), low = *fovx::test::uniform(0, 1) * high;
    const cv::Mat weak = (h >= low) & (h > 0.0), strong = (h >= high) & (h > 0.0);
    cv::Mat labels;
    const int count = cv::connectedComponents(weak, labels, 8, CV_32S);
    std::vector<bool> holds_strong(static_cast<std::size_t>(count), false);
    for (int v = 0; v < h.rows; ++v) {
      for (int u = 0; u < h.cols; ++u) {
        if (strong.at<uchar>(v, u)) holds_strong[static_cast<std::size_t>(labels.at<int>(v, u))] = true;
      }
    }
    const cv::Mat edges = hysteresis(h, {low, high});
    for (int v = 0; v < h.rows; ++v) {
      for (int u = 0; u < h.cols; ++u) {
        const int label = labels.at<int>(v, u);
        const bool expected = label > 0 && holds_strong[static_cast<std::size_t>(label)];
        RC_ASSERT(edges.at<uchar>(v, u) == (expected ? 255 : 0));
      }
    }
  });
}

TEST_CASE("Canny finds the border of a bright square", "[ALG-canny][analytic]") {
  cv::Mat image(20, 20, CV_8U, cv::Scalar(20));
  image(cv::Rect(6, 6, 8, 8)).setTo(220);
  const cv::Mat edges = canny(image, {100, 300}).edges;
  CHECK(cv::countNonZero(edges) > 20);
  for (int v = 0; v < 20; ++v) {
    for (int u = 0; u < 20; ++u) {
      const bool near_border = u >= 4 && u <= 15 && v >= 4 && v <= 15 && !(u >= 8 && u <= 11 && v >= 8 && v <= 11);
      if (edges.at<uchar>(v, u)) CHECK(near_border);
    }
  }
  CHECK(cv::countNonZero(canny(cv::Mat(5, 5, CV_8U, cv::Scalar(9)), {1, 2}).edges) == 0);
  CHECK(cv::countNonZero(canny(cv::Mat(1, 1, CV_8U, cv::Scalar(9)), {1, 2}).edges) == 0);
}

TEST_CASE("Canny agrees with cv::Canny on synthetic scenes (IoU >= 0.95)", "[ALG-canny][property]") {
  rc::prop("edge-set intersection over union with cv::Canny (L2, same thresholds) >= 0.95", [] {
    const cv::Mat scene = fovx::test::synthetic_scene(*rc::gen::inRange(1u, 100000u));
    const HysteresisThresholds t = automatic_thresholds(scene);
    RC_ASSERT(iou_with_opencv(scene, t) >= 0.95);
  });
}

TEST_CASE("Canny agrees with cv::Canny on skimage's photographs (IoU >= 0.95)", "[ALG-canny][oracle]") {
  const auto dir = fovx::test::skimage_data_dir();
  // A missing oracle fails the test: passing without it would claim a comparison that was not made.
  if (!dir) FAIL("python3-skimage's photographs are missing (tools/setup-deps installs them): no oracle to compare with");
  for (const std::string& name : fovx::test::skimage_photographs()) {
    const cv::Mat grey = cv::imread((*dir / name).string(), cv::IMREAD_GRAYSCALE);
    REQUIRE_FALSE(grey.empty());
    const HysteresisThresholds t = automatic_thresholds(grey);
    const double iou = iou_with_opencv(grey, t);
    INFO(name << ": T_l " << t.low << ", T_h " << t.high << ", IoU " << iou);
    CHECK(iou >= 0.95);
  }
}

TEST_CASE("grey values so large that the gradient overflows are named as the image's", "[ALG-canny][bad-input]") {
  cv::Mat image(8, 8, CV_64F, cv::Scalar(0.0));
  image.colRange(4, 8).setTo(1e308);  // a step of 1e308: the Sobel sums reach 4e308
  // The overflow is the image's, not hysteresis' parameter thinned.
  CHECK(fovx::test::rejected_argument([&] { canny(image, HysteresisThresholds{1.0, 2.0}, CannyOptions{false}); }) == "image");
}
