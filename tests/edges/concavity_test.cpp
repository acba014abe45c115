// spec: EQ-2.52, EQ-2.53, ALG-concavity-thresholds, EQ-2.39, ALG-preprocessing-chain, ALG-image-usability,
// ERR-2.20, ERR-2.21, ERR-4.2
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "fovx/core/index.hpp"
#include "fovx/edges/histogram_concavity.hpp"
#include "fovx/edges/preprocessing.hpp"
#include "fovx/edges/segmentation_check.hpp"
#include "support/images.hpp"
#include "support/rejection.hpp"

using namespace fovx;
using fovx::test::rejected_argument;

namespace {

rc::Gen<Histogram> any_histogram() {
  return rc::gen::suchThat(
      rc::gen::container<Histogram>(rc::gen::map(rc::gen::inRange(0, 60), [](int c) { return static_cast<double>(c); })),
      [](const Histogram& h) { return std::any_of(h.begin(), h.end(), [](double c) { return c > 0; }); });
}

double total(const Histogram& h) { return std::accumulate(h.begin(), h.end(), 0.0); }

}  // namespace

TEST_CASE("hull and concavity by hand", "[EQ-2.52][analytic]") {
  const Histogram h{0, 5, 1, 5, 0};
  const std::vector<double> hull = upper_convex_hull(h), k = concavity_depth(h);
  CHECK(hull == std::vector<double>{0, 5, 5, 5, 0});
  CHECK(k == std::vector<double>{0, 0, 4, 0, 0});
  CHECK(upper_convex_hull(Histogram{1, 2, 4, 8, 16}) == std::vector<double>{1, 4.75, 8.5, 12.25, 16});
  CHECK(rejected_argument([] { upper_convex_hull(Histogram{0, 0}); }) == "h");
}

TEST_CASE("the hull lies on or above the histogram, is concave, and touches it at its ends and peak", "[EQ-2.52][property]") {
  rc::prop("h̄ ≥ h, second differences ≤ 0, k ≥ 0, k = 0 at g_s, g_e and at the maximum", [] {
    const Histogram h = *any_histogram();
    const std::vector<double> hull = upper_convex_hull(h), k = concavity_depth(h);
    const OccupiedRange r = occupied_range(h);
    for (int g = r.g_s; g <= r.g_e; ++g) {
      RC_ASSERT(hull[to_index(g)] >= h[to_index(g)] - 1e-9);
      RC_ASSERT(k[to_index(g)] >= 0.0);
      if (g > r.g_s && g < r.g_e) RC_ASSERT(hull[to_index(g - 1)] - 2 * hull[to_index(g)] + hull[to_index(g + 1)] <= 1e-9);
    }
    RC_ASSERT(k[to_index(r.g_s)] == 0.0);
    RC_ASSERT(k[to_index(r.g_e)] == 0.0);
    RC_ASSERT(k[static_cast<std::size_t>(std::max_element(h.begin(), h.end()) - h.begin())] < 1e-9);
  });
}

TEST_CASE("balance by hand, and the printed claim about its maximum", "[EQ-2.53][ERR-2.21][analytic]") {
  CHECK(balance(Histogram{1, 2, 3}) == std::vector<double>{0, 3, 0});
  // A symmetric unimodal histogram whose centre is not the maximum of E: E excludes h(g) itself.
  const std::vector<double> e = balance(Histogram{10, 10, 100, 10, 10});
  CHECK(e[2] == 400.0);
  CHECK(e[1] == 1200.0);
  CHECK(e[3] == 1200.0);
}

TEST_CASE("balance vanishes at the ends, is bounded, and is mirror symmetric for symmetric histograms", "[EQ-2.53][property]") {
  rc::prop("E(g_s) = E(g_e) = 0; E(g) ≤ ((N − h(g))/2)²; h symmetric ⇒ E symmetric and the centre meets its bound", [] {
    Histogram h = *any_histogram();
    const std::vector<double> e = balance(h);
    const OccupiedRange r = occupied_range(h);
    const double n = total(h);
    RC_ASSERT(e[to_index(r.g_s)] == 0.0);
    RC_ASSERT(e[to_index(r.g_e)] == 0.0);
    for (std::size_t g = 0; g < h.size(); ++g) RC_ASSERT(e[g] <= 0.25 * (n - h[g]) * (n - h[g]) + 1e-9);
    Histogram mirrored = h;
    mirrored.insert(mirrored.end(), h.rbegin() + 1, h.rend());  // symmetric about the old last bin
    const std::vector<double> em = balance(mirrored);
    const std::size_t c = h.size() - 1;
    for (std::size_t d = 0; d <= c; ++d) RC_ASSERT(em[c - d] == em[c + d]);
    const double nm = total(mirrored);
    RC_ASSERT(std::abs(em[c] - 0.25 * (nm - mirrored[c]) * (nm - mirrored[c])) < 1e-6 || mirrored[c] == nm);
  });
}

TEST_CASE("thresholds by hand: valley, one bin, no concavity", "[ALG-concavity-thresholds][analytic]") {
  const ConcavityThresholds valley = concavity_thresholds(Histogram{0, 0, 3, 8, 2, 1, 1, 6, 9, 4, 0});
  // The hull runs from 8 (g = 3) to 9 (g = 8): k = 6.2, 7.4, 7.6, 2.8 at g = 4 … 7, deepest at g = 6.
  CHECK(valley.high == 6.0);
  CHECK(valley.low == Approx(2.4).epsilon(1e-15));
  CHECK(valley.source == ConcavityThresholds::Source::deepest_concavity);
  const ConcavityThresholds one = concavity_thresholds(Histogram{0, 0, 7, 0});
  CHECK(one.high == 2.0);  // all of it in one bin: that bin is the threshold (at least 1)
  CHECK(one.source == ConcavityThresholds::Source::single_bin);
  const ConcavityThresholds concave = concavity_thresholds(Histogram{1, 4, 5, 4, 1});
  CHECK(concave.source == ConcavityThresholds::Source::median_fallback);
  CHECK(concave.high == 2.0);
  CHECK(rejected_argument([] { concavity_thresholds(Histogram{1, 0, 1}, ConcavityRule{0.05, 0.6}); }) == "low_ratio");
}

TEST_CASE("thresholds keep their ratio, stay in the occupied range and respect the balance rule", "[ALG-concavity-thresholds][property]") {
  rc::prop("T_l = 0.4 T_h; g_s ≤ T_h ≤ g_e + 1; a concavity pick has E ≥ 0.05 max E and k > 0", [] {
    const Histogram h = *any_histogram();
    const ConcavityThresholds t = concavity_thresholds(h);
    const OccupiedRange r = occupied_range(h);
    RC_ASSERT(std::abs(t.low - 0.4 * t.high) < 1e-12);
    RC_ASSERT(t.high >= r.g_s);
    RC_ASSERT(t.high <= r.g_e + 1);
    if (t.source == ConcavityThresholds::Source::deepest_concavity) {
      const std::vector<double> e = balance(h), k = concavity_depth(h);
      RC_ASSERT(t.balance_at_high >= 0.05 * *std::max_element(e.begin(), e.end()));
      RC_ASSERT(k[static_cast<std::size_t>(t.high)] > 0.0);
    }
  });
}

TEST_CASE("segmentation requirements by hand", "[EQ-2.39][analytic]") {
  const cv::Size size(2, 2);
  CHECK(check_segmentation({{{0, 0}, {1, 0}}, {{0, 1}, {1, 1}}}, size).holds());
  CHECK(check_segmentation({{{0, 0}, {1, 0}}, {{0, 1}}}, size).unassigned.size() == 1);
  CHECK(check_segmentation({{{0, 0}, {1, 0}, {0, 1}}, {{0, 1}, {1, 1}}}, size).overlapping.size() == 1);
  CHECK(check_segmentation({{{0, 0}, {1, 1}}, {{1, 0}, {0, 1}}}, size).disconnected.size() == 2);
  CHECK(check_segmentation({{{0, 0}, {1, 0}, {0, 1}, {1, 1}, {2, 0}}}, size).outside.size() == 1);
}

TEST_CASE("pixels outside the image are reported as outside and leave a segment's connectivity to the pixels it owns",
          "[EQ-2.39][analytic]") {
  // The eval fuzzer's input: a segment listed from a pixel below the image was flood-filled from there
  // (a write outside the image's mask, and every owned pixel counted unreached).
  const cv::Size size(2, 2);
  const SegmentationCheck first_outside = check_segmentation({{{0, 5}, {0, 0}, {1, 0}, {0, 1}, {1, 1}}}, size);
  CHECK(first_outside.outside == std::vector<cv::Point>{{0, 5}});
  CHECK(first_outside.disconnected.empty());
  CHECK(first_outside.unassigned.empty());
  const SegmentationCheck last_outside = check_segmentation({{{0, 0}, {1, 0}, {0, 1}, {1, 1}, {2, 0}}}, size);
  CHECK(last_outside.disconnected.empty());
  CHECK(check_segmentation({{{0, 0}, {-1, 0}, {1, 1}}, {{1, 0}, {0, 1}}}, size).disconnected == std::vector<int>{0, 1});
  CHECK(check_segmentation({{{7, 7}}, {{0, 0}, {1, 0}, {0, 1}, {1, 1}}}, size).holds() == false);
  CHECK(check_segmentation({{{7, 7}}, {{0, 0}, {1, 0}, {0, 1}, {1, 1}}}, size).disconnected.empty());
}

TEST_CASE("connected components of any label image are a segmentation, and breaking one requirement is seen", "[EQ-2.39][property]") {
  rc::prop("components of a random image hold; dropping a pixel breaks completeness, doubling it disjointness", [] {
    const cv::Mat image = *fovx::test::random_grey_image(10) > 128;
    cv::Mat labels;
    const int n = cv::connectedComponents(image, labels, 4, CV_32S);
    cv::Mat inverse_labels;
    const int m = cv::connectedComponents(~image, inverse_labels, 4, CV_32S);
    Segments segments(static_cast<std::size_t>(n - 1 + m - 1));
    for (int v = 0; v < image.rows; ++v) {
      for (int u = 0; u < image.cols; ++u) {
        const int id = image.at<uchar>(v, u) ? labels.at<int>(v, u) - 1 : n - 1 + inverse_labels.at<int>(v, u) - 1;
        segments[static_cast<std::size_t>(id)].emplace_back(u, v);
      }
    }
    RC_ASSERT(check_segmentation(segments, image.size()).holds());
    Segments doubled = segments;
    doubled.push_back({segments.front().front()});
    RC_ASSERT(!check_segmentation(doubled, image.size()).overlapping.empty());
    segments.front().pop_back();
    RC_ASSERT(!check_segmentation(segments, image.size()).unassigned.empty());
  });
}

TEST_CASE("the preprocessing chain on hand-made images", "[ALG-preprocessing-chain][ALG-image-usability][ERR-2.20][analytic]") {
  const PreprocessingResult constant = preprocess_camera_image(cv::Mat(8, 8, CV_8U, cv::Scalar(128)));
  CHECK(constant.canny.edges.size() == cv::Size(4, 4));
  CHECK(cv::countNonZero(constant.canny.edges) == 0);
  CHECK(constant.thresholds.high == 1.0);
  CHECK(constant.usability.usable);
  const PreprocessingResult black = preprocess_camera_image(cv::Mat(8, 8, CV_8U, cv::Scalar(0)));
  CHECK_FALSE(black.usability.usable);
  CHECK(image_usability(cv::Mat(1, 4, CV_8U, cv::Scalar(255))).saturated_fraction == 1.0);
  CHECK(rejected_argument([] { preprocess_camera_image(cv::Mat(4, 4, CV_32F)); }) == "image");
  CHECK(rejected_argument([] { preprocess_camera_image(cv::Mat()); }) == "image");
  cv::Mat step(40, 40, CV_8U, cv::Scalar(30));
  step(cv::Rect(20, 0, 20, 40)).setTo(220);
  const PreprocessingResult r = preprocess_camera_image(step);
  CHECK(cv::countNonZero(r.canny.edges.col(9) | r.canny.edges.col(10)) >= 18);
  // The grey-level histogram puts T_h at a grey value, not at a gradient magnitude (ERR-2.20).
  PreprocessingParameters grey;
  grey.histogram = ThresholdHistogram::grey_level;
  CHECK(preprocess_camera_image(step, grey).threshold_histogram.size() == 256);
}

TEST_CASE("the pyramid stage is cv::pyrDown, not the printed mean of four pixels", "[ALG-preprocessing-chain][ERR-4.2][analytic]") {
  const cv::Mat image = fovx::test::synthetic_scene(7, {64, 48});
  const PreprocessingResult r = preprocess_camera_image(image);
  cv::Mat pyramid, mean_of_four;
  cv::pyrDown(r.equalised, pyramid);
  cv::resize(r.equalised, mean_of_four, cv::Size(32, 24), 0, 0, cv::INTER_AREA);
  CHECK(cv::norm(r.pyramid, pyramid, cv::NORM_INF) == 0);
  CHECK(cv::norm(r.pyramid, mean_of_four, cv::NORM_INF) > 0);
}

TEST_CASE("the printed mean of four pixels is an option: 2×2 means by hand", "[ALG-preprocessing-chain][ERR-4.2][analytic]") {
  // After equalisation a 5×3 image of the grey levels below; its 2×2 blocks (the last column and row have
  // none) round to nearest, halves up: (a + b + c + d + 2) div 4.
  cv::Mat image = (cv::Mat_<unsigned char>(3, 5) << 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150);
  PreprocessingParameters p;
  p.pyramid = PyramidDownsampling::mean_of_four;
  const PreprocessingResult r = preprocess_camera_image(image, p);
  REQUIRE(r.pyramid.size() == cv::Size(2, 1));
  const auto& e = r.equalised;
  for (int u = 0; u < 2; ++u) {
    const int sum = e.at<unsigned char>(0, 2 * u) + e.at<unsigned char>(0, 2 * u + 1) + e.at<unsigned char>(1, 2 * u) +
                    e.at<unsigned char>(1, 2 * u + 1);
    CHECK(r.pyramid.at<unsigned char>(0, u) == (sum + 2) / 4);
  }
  CHECK(rejected_argument([&] { preprocess_camera_image(cv::Mat(1, 5, CV_8U, cv::Scalar(7)), p); }) == "image");
}

TEST_CASE("the chain is deterministic, binary, half-sized, and its usability is a fraction",
          "[ALG-preprocessing-chain][ALG-image-usability][property]") {
  rc::prop("two runs agree byte for byte; edges ∈ {0, 255}; size ⌈w/2⌉ × ⌈h/2⌉; 0 ≤ saturated ≤ 1", [] {
    const cv::Mat image = *fovx::test::random_grey_image(24);
    const PreprocessingResult a = preprocess_camera_image(image), b = preprocess_camera_image(image);
    RC_ASSERT(cv::norm(a.canny.edges, b.canny.edges, cv::NORM_INF) == 0);
    RC_ASSERT(a.canny.edges.size() == cv::Size((image.cols + 1) / 2, (image.rows + 1) / 2));
    RC_ASSERT(cv::countNonZero(a.canny.edges) == cv::countNonZero(a.canny.edges == 255));
    RC_ASSERT(a.usability.saturated_fraction >= 0.0);
    RC_ASSERT(a.usability.saturated_fraction <= 1.0);
  });
}

TEST_CASE("the histogram of ridge magnitudes refuses a ridge that is not a finite double, naming stages.thinned",
          "[ALG-preprocessing-chain][analytic]") {
  CannyStages stages;
  stages.thinned = cv::Mat(3, 3, CV_64F, cv::Scalar(0.0));
  stages.thinned.at<double>(1, 2) = 2.5;
  const Histogram counted = threshold_histogram(stages, cv::Mat(), ThresholdHistogram::gradient_magnitude);
  CHECK(counted == Histogram{0.0, 0.0, 1.0});  // one ridge, in bin ⌊2.5⌋ = 2
  for (const double bad : {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    stages.thinned.at<double>(1, 2) = bad;
    CHECK(fovx::test::rejection_message([&] { threshold_histogram(stages, cv::Mat(), ThresholdHistogram::gradient_magnitude); }) ==
          "argument 'stages.thinned': pixel (u 2, v 1) must be finite");
  }
  stages.thinned = cv::Mat(3, 3, CV_32F, cv::Scalar(1.0F));
  CHECK(rejected_argument([&] { threshold_histogram(stages, cv::Mat(), ThresholdHistogram::gradient_magnitude); }) == "stages.thinned");
}
