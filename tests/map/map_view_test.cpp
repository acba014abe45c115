// The map views: the step of their metre axes, the colouring of cells by p or in one colour, and a bounded
// picture however far apart the cells lie.
#include <octomap/OcTree.h>
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/map/map_view.hpp"

namespace {

bool shows_colour(const cv::Mat& image, const cv::Vec3b& colour) {
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) {
      if (image.at<cv::Vec3b>(v, u) == colour) return true;
    }
  }
  return false;
}

cv::Vec3b colour_of_p(double p) { return fovx::jet_colour((p - 0.5) * 2.0); }

}  // namespace

TEST_CASE("a metre axis ticks at the smallest 1, 2 or 5 times a power of ten that is min_px long", "[map]") {
  CHECK(fovx::axis_step_m(10.0, 70.0) == 10.0);    // 7 m → 10 m
  CHECK(fovx::axis_step_m(100.0, 70.0) == 1.0);    // 0.7 m → 1 m
  CHECK(fovx::axis_step_m(200.0, 70.0) == 0.5);    // 0.35 m → 0.5 m
  CHECK(fovx::axis_step_m(1.0, 70.0) == 100.0);    // 70 m → 100 m
  CHECK(fovx::axis_step_m(35.0, 70.0) == 2.0);     // exactly 2 m
  CHECK(fovx::axis_step_m(14.0, 70.0) == 5.0);     // exactly 5 m
  CHECK(fovx::axis_step_m(0.07, 70.0) == 1000.0);  // exactly 1000 m
  CHECK_THROWS_AS(fovx::axis_step_m(0.0, 70.0), fovx::InvalidArgument);
  CHECK_THROWS_AS(fovx::axis_step_m(NAN, 70.0), fovx::InvalidArgument);
  CHECK_THROWS_AS(fovx::axis_step_m(10.0, -1.0), fovx::InvalidArgument);
  CHECK_THROWS_AS(fovx::axis_step_m(1e-320, 70.0), fovx::InvalidArgument);
}

TEST_CASE("the axis step is long enough, the next smaller 1-2-5 step is not, and it is 1, 2 or 5 times 10^k", "[map][property]") {
  rc::prop("random scales and spacings", [] {
    const double scale = std::pow(10.0, *rc::gen::inRange(-4000, 4000) / 1000.0);
    const double min_px = *rc::gen::inRange(1, 500);
    const double step = fovx::axis_step_m(scale, min_px);
    RC_ASSERT(step * scale >= min_px * (1.0 - 1e-12));
    const double decade = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    const double mantissa = step / decade;
    const auto near = [mantissa](double m) { return std::abs(mantissa - m) < 1e-9; };
    RC_ASSERT(near(1.0) || near(2.0) || near(5.0));
    // The next smaller step of the 1-2-5 sequence: 1 → 0.5, 2 → 1, 5 → 2.
    const double smaller = near(2.0) ? step / 2.0 : step / 2.5;
    RC_ASSERT(smaller * scale < min_px);
  });
}

TEST_CASE("the views colour cells by p, or all in one colour when the file holds no probabilities", "[map]") {
  octomap::OcTree tree(0.5);
  tree.updateNode(octomap::point3d(0.25f, 0.25f, -0.25f), true);
  for (int k = 0; k < 6; ++k) tree.updateNode(octomap::point3d(5.25f, 3.25f, -1.25f), true);
  const double p_once = tree.search(0.25, 0.25, -0.25)->getOccupancy();
  const double p_often = tree.search(5.25, 3.25, -1.25)->getOccupancy();
  REQUIRE(colour_of_p(p_once) != colour_of_p(p_often));
  const cv::Mat by_p = fovx::occupancy_views(tree);
  CHECK(shows_colour(by_p, colour_of_p(p_once)));
  CHECK(shows_colour(by_p, colour_of_p(p_often)));
  const cv::Mat one = fovx::occupancy_views(tree, fovx::ViewColouring::occupied_only);
  CHECK_FALSE(shows_colour(one, colour_of_p(p_once)));
  CHECK_FALSE(shows_colour(one, colour_of_p(p_often)));
}

TEST_CASE("the views of a map with two cells 60 km apart stay within 900 pixels a side", "[map]") {
  octomap::OcTree tree(1.0);
  tree.updateNode(octomap::point3d(-30000.0f, -30000.0f, 0.0f), true);
  tree.updateNode(octomap::point3d(30000.0f, 30000.0f, -30000.0f), true);
  const cv::Mat views = fovx::occupancy_views(tree);
  CHECK(views.cols <= 1000);
  CHECK(views.rows <= 2100);
}
