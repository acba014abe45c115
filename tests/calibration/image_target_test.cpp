// The target's corners in the image: drawn triangles with known corners, and the simulated views.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "fovx/calibration/image_target.hpp"
#include "fovx/sensors/camera_model.hpp"
#include "fovx/sim/simulation.hpp"
#include "support/geometry_generators.hpp"

using namespace fovx;

namespace {

// A black triangle with corners a, b, c inside a white triangle 1.4 times its size, on a mid-grey
// background, drawn at 8× and averaged down, so edges are anti-aliased as a camera's are.
cv::Mat drawn_target(const Vec2& a, const Vec2& b, const Vec2& c, int width = 160, int height = 120) {
  constexpr int k = 8;
  cv::Mat big(height * k, width * k, CV_8UC1, cv::Scalar(120));
  const Vec2 g = (a + b + c) / 3.0;
  const auto polygon = [&](double scale) {
    std::vector<cv::Point> p;
    for (const Vec2* v : {&a, &b, &c}) {
      const Vec2 q = g + scale * (*v - g);
      // Pixel centres at integers: a point x maps to the big image's x·k + (k − 1)/2.
      p.emplace_back(static_cast<int>(std::lround((q.x() * k + 0.5 * (k - 1)) * 16)),
                     static_cast<int>(std::lround((q.y() * k + 0.5 * (k - 1)) * 16)));
    }
    return p;
  };
  cv::fillPoly(big, std::vector<std::vector<cv::Point>>{polygon(1.4)}, cv::Scalar(230), cv::LINE_8, 4);
  cv::fillPoly(big, std::vector<std::vector<cv::Point>>{polygon(1.0)}, cv::Scalar(15), cv::LINE_8, 4);
  cv::Mat small;
  cv::resize(big, small, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  return small;
}

const DistortionCoefficients kNoDistortion{};

}  // namespace

TEST_CASE("the corners of a drawn target to a fraction of a pixel, labelled apex, left, right", "[ALG-target-image-corners][analytic]") {
  const Vec2 a(80.3, 20.6), b(40.2, 90.1), c(120.7, 88.4);
  std::string why;
  const auto corners = image_target_corners(drawn_target(a, b, c), kNoDistortion, Vec2(79.5, 59.5), CornerSearch{}, why);
  REQUIRE(corners);
  CHECK((corners->a_px - a).norm() < 0.3);
  CHECK((corners->b_px - b).norm() < 0.3);
  CHECK((corners->c_px - c).norm() < 0.3);
  const cv::Mat nothing(120, 160, CV_8UC1, cv::Scalar(128));
  CHECK_FALSE(image_target_corners(nothing, kNoDistortion, Vec2(79.5, 59.5), CornerSearch{}, why));
  CHECK(why.find("no dark triangle") == 0);
  // A dark triangle on a dark background (no white border) merges with it: not the target.
  cv::Mat bare(120, 160, CV_8UC1, cv::Scalar(20));
  cv::rectangle(bare, cv::Rect(0, 0, 40, 120), cv::Scalar(230), cv::FILLED);
  std::vector<cv::Point> t{{100, 20}, {60, 90}, {140, 88}};
  cv::fillPoly(bare, std::vector<std::vector<cv::Point>>{t}, cv::Scalar(10));
  CHECK_FALSE(image_target_corners(bare, kNoDistortion, Vec2(79.5, 59.5), CornerSearch{}, why));
}

TEST_CASE("drawn targets anywhere, turned and scaled, give their corners within half a pixel", "[ALG-target-image-corners][property]") {
  rc::prop("random triangles", [] {
    const Vec2 centre(*test::uniform(90, 110), *test::uniform(75, 85));
    const double size = *test::uniform(28, 40), turn = *test::uniform(-0.35, 0.35);
    const auto corner = [&](double angle) { return Vec2(centre + size * Vec2(std::cos(angle + turn), std::sin(angle + turn))); };
    const Vec2 a = corner(-M_PI / 2), b = corner(-M_PI / 2 - 2 * M_PI / 3), c = corner(-M_PI / 2 + 2 * M_PI / 3);
    std::string why;
    const auto found = image_target_corners(drawn_target(a, b, c, 200, 160), kNoDistortion, Vec2(99.5, 79.5), CornerSearch{}, why);
    RC_ASSERT(found.has_value());
    RC_ASSERT((found->a_px - a).norm() < 0.5);
    RC_ASSERT((found->b_px - (b.x() < c.x() ? b : c)).norm() < 0.5);
    RC_ASSERT((found->c_px - (b.x() < c.x() ? c : b)).norm() < 0.5);
  });
}

TEST_CASE("a triangle with a 12 degree corner is the target seen nearly edge-on: skipped with the reason",
          "[ALG-target-image-corners][analytic]") {
  // a = (20, 20), b = (20, 100), c = (400, 60): the angle at c is 2·atan(40/380) = 12.02°, below the
  // default 15°; with min_corner_angle_deg = 10 the same image gives its corners.
  const cv::Mat image = drawn_target(Vec2(20, 20), Vec2(20, 100), Vec2(400, 60), 420, 120);
  std::string why;
  CHECK_FALSE(image_target_corners(image, kNoDistortion, Vec2(209.5, 59.5), CornerSearch{}, why));
  CHECK(why.find("degenerate view") != std::string::npos);
  CHECK(why.find("edge-on") != std::string::npos);
  CornerSearch lenient;
  lenient.min_corner_angle_deg = 10.0;
  const auto corners = image_target_corners(image, kNoDistortion, Vec2(209.5, 59.5), lenient, why);
  REQUIRE(corners);
  CHECK((corners->c_px - Vec2(400, 60)).norm() < 2.0);  // a sharp corner: cornerSubPix's window sees both sides
}
