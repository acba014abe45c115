#include <catch2/catch.hpp>

#include "fovx/report/line_chart.hpp"
#include "support/tolerances.hpp"

using namespace fovx::report;

TEST_CASE("round ticks: the multiples inside the range of the least 1, 2 or 5 × 10^k step with at most the wanted steps",
          "[report][analytic]") {
  CHECK(round_ticks(0.0, 8716.0, 6) == std::vector<double>{0, 2000, 4000, 6000, 8000});  // 8716/6 = 1453 → 2000
  CHECK(round_ticks(0.0, 16.14, 8) == std::vector<double>{0, 5, 10, 15});                // 2.02 → 5
  CHECK(round_ticks(0.0, 16.14, 10) == std::vector<double>{0, 2, 4, 6, 8, 10, 12, 14, 16});
  const std::vector<double> fine = round_ticks(-0.3, 1.0, 6);  // 0.217 → 0.5
  REQUIRE(fine.size() == 3);
  CHECK(fine.front() == 0.0);
  CHECK(fine.back() == fovx::test::near_exact(1.0));
  CHECK(round_ticks(1.0, 1.0, 6) == std::vector<double>{1.0});
}

TEST_CASE("a chart has the asked size and names a series without one value per x", "[report][analytic]") {
  LineChart chart{"t", "x", "y", {0.0, 1.0, 2.0}, {{"a", cv::Scalar(255, 0, 0), {0.0, 1.0, 4.0}}}};
  const cv::Mat image = line_chart_image(chart, 640, 360);
  CHECK(image.cols == 640);
  CHECK(image.rows == 360);
  CHECK(image.type() == CV_8UC3);
  // The curve's colour is drawn.
  std::vector<cv::Mat> channels;
  cv::split(image, channels);
  CHECK(cv::countNonZero((channels[0] == 255) & (channels[1] == 0) & (channels[2] == 0)) > 0);
  chart.series[0].y.pop_back();
  CHECK_THROWS_WITH(line_chart_image(chart), Catch::Contains("chart.series"));
}
