// The snapshot against the truth: the polygons' range image, the error histogram and the coverage counts.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/fusion/range_comparison.hpp"
#include "support/cameras.hpp"
#include "support/geometry_generators.hpp"
#include "support/tolerances.hpp"

using namespace fovx;

TEST_CASE("quantiles and shares of range errors in millimetre bins, by hand", "[fusion][analytic]") {
  RangeErrorHistogram h;
  CHECK(std::isnan(h.quantile_m(0.5)));
  for (const double e : {0.0, -0.0104, 0.02, 0.3, -0.6, 250.0}) h.add(e);
  CHECK(h.count() == 6);
  CHECK(h.quantile_m(0.5) == fovx::test::near_exact(0.02));  // the third of six
  CHECK(h.quantile_m(0.0) == 0.0);
  CHECK(h.quantile_m(0.8) == fovx::test::near_exact(0.6));  // the fifth
  CHECK(std::isinf(h.quantile_m(1.0)));                     // beyond 100 m
  CHECK(h.share_within(0.25) == fovx::test::near_exact(3.0 / 6));
  CHECK(h.share_within(0.5) == fovx::test::near_exact(4.0 / 6));
  RangeErrorHistogram g;
  g.add(0.0105);
  g.add(h);
  CHECK(g.count() == 7);
  CHECK(g.quantile_m(0.3) == fovx::test::near_exact(0.011));  // 0.0104 and 0.0105 both fall in (0.010, 0.011]
}

TEST_CASE("coverage, the part beyond the laser and the errors of three pixels, by hand", "[fusion][analytic]") {
  cv::Mat approximated(2, 2, CV_32FC1, cv::Scalar(NAN)), truth(2, 2, CV_32FC1, cv::Scalar(NAN)), reach(2, 2, CV_8UC1, cv::Scalar(0));
  approximated.at<float>(0, 0) = 10.0f;
  truth.at<float>(0, 0) = 10.5f;
  approximated.at<float>(0, 1) = 5.0f;  // against the sky
  approximated.at<float>(1, 0) = 7.0f;
  truth.at<float>(1, 0) = 7.0f;
  reach.at<unsigned char>(1, 0) = 255;
  truth.at<float>(1, 1) = 3.0f;  // truth without approximation
  const RangeComparison c = compare_ranges(approximated, truth, reach);
  CHECK(c.pixels == 4);
  CHECK(c.covered == 3);
  CHECK(c.covered_beyond_laser == 2);
  CHECK(c.against_sky == 1);
  CHECK(c.errors.count() == 2);
  CHECK(c.errors.share_within(0.25) == fovx::test::near_exact(0.5));
  CHECK_THROWS_WITH(compare_ranges(approximated, cv::Mat(3, 2, CV_32FC1), reach), Catch::Contains("true_m"));
}

TEST_CASE("a wall's polygon seen straight on has range z/cos of each pixel's ray", "[fusion][property]") {
  rc::prop("random walls and polygon sizes", [] {
    const Camera camera = test::pinhole_camera(64, 48, 50.0);
    const double z = *test::uniform(1, 40), half = *test::uniform(1, 20);
    SurfacePolygon polygon{Plane{Vec3(0, 0, z), Vec3::UnitX(), -Vec3::UnitY(), Vec3(0, 0, -1)}, {}};
    const Vec2 corners[4] = {
        {31.5 - half, 23.5 - half}, {31.5 + half, 23.5 - half}, {31.5 + half, 23.5 + half}, {31.5 - half, 23.5 + half}};
    for (int k = 0; k < 4; ++k) polygon.corners[static_cast<std::size_t>(k)].q_ideal_px = corners[k];
    const PixelGrid grid = pixel_grid(camera);
    const cv::Mat range = polygon_range_image({polygon}, grid, camera.width_px, camera.height_px, 1e9);
    for (int v = 0; v < camera.height_px; ++v) {
      for (int u = 0; u < camera.width_px; ++u) {
        const bool inside = std::abs(u - 31.5) <= half && std::abs(v - 23.5) <= half;
        const float r = range.at<float>(v, u);
        RC_ASSERT(std::isnan(r) == !inside);
        if (inside) RC_ASSERT(std::abs(r - z * std::hypot(1.0, std::hypot(u - 31.5, v - 23.5) / 50.0)) < 1e-4 * z);
      }
    }
  });
}
