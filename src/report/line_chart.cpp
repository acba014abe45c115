#include "fovx/report/line_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "fovx/core/invalid_argument.hpp"

namespace fovx::report {
namespace {

constexpr int kLeft = 90, kTop = 44, kBottom = 60, kLegendWidth = 230;
const cv::Scalar kBlack(0, 0, 0), kGrid(225, 225, 225), kWhite(255, 255, 255);

struct Range {
  double lo = 0.0, hi = 1.0;
};

Range finite_range(const std::vector<double>& values, Range r) {
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    r.lo = std::min(r.lo, v);
    r.hi = std::max(r.hi, v);
  }
  if (r.hi <= r.lo) r.hi = r.lo + 1.0;
  return r;
}

std::string tick_text(double v) {
  char text[32];
  const double magnitude = std::abs(v);
  if (magnitude >= 1000.0 && magnitude < 1e12 && v == std::round(v)) {
    std::snprintf(text, sizeof text, "%.0f", v);
  } else if (magnitude >= 1e12 || (magnitude < 0.01 && v != 0.0)) {
    std::snprintf(text, sizeof text, "%.3g", v);
  } else {
    std::snprintf(text, sizeof text, "%g", std::round(v * 1e6) / 1e6);
  }
  return text;
}

struct Frame {
  cv::Rect plot;
  Range x, y;
  cv::Point at(double xv, double yv) const {
    return cv::Point(plot.x + static_cast<int>(std::lround((xv - x.lo) / (x.hi - x.lo) * plot.width)),
                     plot.y + plot.height - static_cast<int>(std::lround((yv - y.lo) / (y.hi - y.lo) * plot.height)));
  }
};

void draw_text(cv::Mat& image, const std::string& text, cv::Point at, double scale = 0.45) {
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, kBlack, 1, cv::LINE_AA);
}

int text_width(const std::string& text, double scale = 0.45) {
  int baseline = 0;
  return cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline).width;
}

void draw_axes(cv::Mat& image, const Frame& f, const LineChart& chart, const std::vector<double>& x_ticks,
               const std::vector<double>& y_ticks) {
  for (const double t : x_ticks) {
    const cv::Point p = f.at(t, f.y.lo);
    cv::line(image, cv::Point(p.x, f.plot.y), p, kGrid, 1);
    const std::string text = tick_text(t);
    draw_text(image, text, cv::Point(p.x - text_width(text) / 2, p.y + 20));
  }
  for (const double t : y_ticks) {
    const cv::Point p = f.at(f.x.lo, t);
    cv::line(image, p, cv::Point(f.plot.x + f.plot.width, p.y), kGrid, 1);
    const std::string text = tick_text(t);
    draw_text(image, text, cv::Point(p.x - 8 - text_width(text), p.y + 5));
  }
  cv::rectangle(image, f.plot, kBlack, 1);
  draw_text(image, chart.title, cv::Point(kLeft, 26), 0.6);
  draw_text(image, chart.x_label, cv::Point(f.plot.x + f.plot.width / 2 - text_width(chart.x_label) / 2, image.rows - 14));
  cv::Mat label(26, std::max(1, text_width(chart.y_label) + 8), CV_8UC3, kWhite);
  draw_text(label, chart.y_label, cv::Point(4, 18));
  cv::rotate(label, label, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int top = std::max(0, f.plot.y + f.plot.height / 2 - label.rows / 2);
  if (top + label.rows <= image.rows) label.copyTo(image(cv::Rect(4, top, label.cols, label.rows)));
}

void draw_series(cv::Mat& image, const Frame& f, const std::vector<double>& x, const ChartSeries& s) {
  std::vector<cv::Point> run;
  const auto flush = [&] {
    if (run.size() > 1) cv::polylines(image, run, false, s.colour_bgr, 2, cv::LINE_AA);
    if (run.size() == 1) cv::circle(image, run.front(), 2, s.colour_bgr, cv::FILLED, cv::LINE_AA);
    run.clear();
  };
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::isfinite(s.y[i]) && std::isfinite(x[i])) {
      run.push_back(f.at(x[i], s.y[i]));
    } else {
      flush();
    }
  }
  flush();
}

void draw_legend(cv::Mat& image, const Frame& f, const std::vector<ChartSeries>& series) {
  int y = f.plot.y + 14;
  const int x = f.plot.x + f.plot.width + 18;
  for (const ChartSeries& s : series) {
    cv::line(image, cv::Point(x, y - 4), cv::Point(x + 26, y - 4), s.colour_bgr, 3, cv::LINE_AA);
    draw_text(image, s.label, cv::Point(x + 34, y));
    y += 24;
  }
}

}  // namespace

std::vector<double> round_ticks(double lo, double hi, int wanted) {
  if (!(hi > lo) || wanted < 1) return {lo};
  const double raw = (hi - lo) / wanted;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * power;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return ticks;
}

cv::Mat line_chart_image(const LineChart& chart, int width_px, int height_px) {
  for (const ChartSeries& s : chart.series) {
    if (s.y.size() != chart.x.size()) throw InvalidArgument("chart.series", "'" + s.label + "' has not one value per x");
  }
  cv::Mat image(height_px, width_px, CV_8UC3, kWhite);
  Range y{0.0, 0.0};
  for (const ChartSeries& s : chart.series) y = finite_range(s.y, y);
  const Range x = finite_range(chart.x, Range{chart.x.empty() ? 0.0 : chart.x.front(), chart.x.empty() ? 1.0 : chart.x.front()});
  std::vector<double> y_ticks = round_ticks(y.lo, y.hi, 6);
  // One more tick above the highest value, so that no curve runs along the frame.
  if (y_ticks.size() > 1) y_ticks.push_back(y_ticks.back() + (y_ticks[1] - y_ticks[0]));
  y = Range{std::min(y.lo, y_ticks.front()), std::max(y.hi, y_ticks.back())};
  const Frame f{cv::Rect(kLeft, kTop, width_px - kLeft - kLegendWidth, height_px - kTop - kBottom), x, y};
  draw_axes(image, f, chart, round_ticks(x.lo, x.hi, 10), y_ticks);
  for (const ChartSeries& s : chart.series) draw_series(image, f, chart.x, s);
  draw_legend(image, f, chart.series);
  return image;
}

}  // namespace fovx::report
