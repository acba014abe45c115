#pragma once
// Curves over time as a picture (Figs. 4.36–4.38 of §4.6.2): axes with round ticks, a light grid and the
// legend beside the plot, where it cannot cover a curve.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace fovx::report {

struct ChartSeries {
  std::string label;
  cv::Scalar colour_bgr;
  std::vector<double> y;  ///< one per x; a non-finite value breaks the line
};

struct LineChart {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<double> x;
  std::vector<ChartSeries> series;
};

/// The multiples inside [lo, hi] of the least step of 1, 2 or 5 times a power of ten that divides the range
/// into at most `wanted` steps; {lo} for an empty range.
std::vector<double> round_ticks(double lo, double hi, int wanted);

/// The chart as a CV_8UC3 picture of width × height pixels. Every series must have one value per x (an
/// InvalidArgument naming chart.series otherwise); the y axis spans 0 and every finite value.
cv::Mat line_chart_image(const LineChart& chart, int width_px = 960, int height_px = 540);

}  // namespace fovx::report
