#include "fovx/map/map_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "fovx/core/invalid_argument.hpp"

namespace fovx {
namespace {

struct Voxel {
  double north, east, up, size, p;
};

// Room beside each view for the vertical axis's labels and below it for the horizontal axis's.
constexpr int kLeftMargin = 56, kBottomMargin = 22, kRightMargin = 12, kTitleHeight = 22, kLegendHeight = 50;
constexpr double kTickSpacingPx = 70.0;
const cv::Scalar kBlack(0, 0, 0), kWhite(255, 255, 255), kOneColour(70, 70, 70);

// The JET colour of p from 0.5 (blue) to 1 (red), or the one colour for every cell.
cv::Scalar colour_of(double p, ViewColouring colouring) {
  if (colouring == ViewColouring::occupied_only) return kOneColour;
  const cv::Vec3b c = jet_colour((p - 0.5) * 2.0);
  return cv::Scalar(c[0], c[1], c[2]);
}

void put_text(cv::Mat& image, const std::string& text, cv::Point at, double size = 0.4) {
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, size, kBlack, 1, cv::LINE_AA);
}

int text_width(const std::string& text) {
  int baseline = 0;
  return cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.4, 1, &baseline).width;
}

std::string metres(double value_m) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value_m);
  return text;
}

// What one view shows: its axes (h to the right, v up, d larger in front) and where its picture starts in o.
struct ViewAxes {
  double Voxel::*h;
  double Voxel::*v;
  double Voxel::*d;
  double h0_m, v0_m, h_extent_m, v_extent_m;
};

cv::Mat cells_drawn(std::vector<Voxel> voxels, const ViewAxes& a, double scale, ViewColouring colouring) {
  const int width = static_cast<int>(a.h_extent_m * scale) + 1, height = static_cast<int>(a.v_extent_m * scale) + 1;
  cv::Mat image(height, width, CV_8UC3, kWhite);
  std::sort(voxels.begin(), voxels.end(), [d = a.d](const Voxel& x, const Voxel& y) { return x.*d < y.*d; });
  for (const Voxel& x : voxels) {
    // Both edges of a cell rounded alike, so that neighbouring cells meet without a gap.
    const auto px = [scale](double offset_m) { return static_cast<int>(std::floor(offset_m * scale)); };
    const int left = px(x.*a.h - 0.5 * x.size - a.h0_m), right = px(x.*a.h + 0.5 * x.size - a.h0_m);
    const int bottom = px(x.*a.v - 0.5 * x.size - a.v0_m), top = px(x.*a.v + 0.5 * x.size - a.v0_m);
    const cv::Rect cell(left, height - std::max(top, bottom + 1), std::max(1, right - left), std::max(1, top - bottom));
    cv::rectangle(image, cell, colour_of(x.p, colouring), cv::FILLED);
  }
  return image;
}

// The multiples of step within [start, start + extent], as whole multiples so that labels stay round.
std::vector<double> ticks(double start_m, double extent_m, double step_m) {
  std::vector<double> t;
  for (double k = std::ceil(start_m / step_m); k * step_m <= start_m + extent_m; ++k) t.push_back(k * step_m);
  return t;
}

// The view's cells with a frame, ticks and labels in metres: left and below.
cv::Mat view_on_axes(const std::vector<Voxel>& voxels, const ViewAxes& a, double scale, ViewColouring colouring) {
  const cv::Mat cells = cells_drawn(voxels, a, scale, colouring);
  cv::Mat panel(cells.rows + kBottomMargin, kLeftMargin + cells.cols + kRightMargin, CV_8UC3, kWhite);
  cells.copyTo(panel(cv::Rect(kLeftMargin, 0, cells.cols, cells.rows)));
  cv::rectangle(panel, cv::Rect(kLeftMargin - 1, 0, cells.cols + 1, cells.rows + 1), kBlack, 1);
  const double step = axis_step_m(scale, kTickSpacingPx);
  for (const double t : ticks(a.h0_m, a.h_extent_m, step)) {
    const int x = kLeftMargin + static_cast<int>(std::lround((t - a.h0_m) * scale));
    cv::line(panel, cv::Point(x, cells.rows), cv::Point(x, cells.rows + 4), kBlack, 1);
    put_text(panel, metres(t), cv::Point(x - text_width(metres(t)) / 2, cells.rows + 17));
  }
  for (const double t : ticks(a.v0_m, a.v_extent_m, step)) {
    const int y = cells.rows - static_cast<int>(std::lround((t - a.v0_m) * scale));
    cv::line(panel, cv::Point(kLeftMargin - 5, y), cv::Point(kLeftMargin - 1, y), kBlack, 1);
    put_text(panel, metres(t), cv::Point(kLeftMargin - 8 - text_width(metres(t)), y + 4));
  }
  return panel;
}

// The colour bar of p (or what the one colour means) and a scale bar.
void draw_legend(cv::Mat& out, double scale, ViewColouring colouring) {
  const int bottom = out.rows - 12;
  if (colouring == ViewColouring::by_probability) {
    for (int k = 0; k <= 100; ++k) {
      cv::line(out, cv::Point(150 + 2 * k, bottom - 10), cv::Point(150 + 2 * k, bottom), colour_of(0.5 + k / 200.0, colouring), 2);
    }
    put_text(out, "p = 0.5", cv::Point(90, bottom));
    put_text(out, "1.0", cv::Point(356, bottom));
  } else {
    cv::rectangle(out, cv::Rect(10, bottom - 10, 10, 10), kOneColour, cv::FILLED);
    put_text(out, "occupied (the file holds no probabilities)", cv::Point(26, bottom));
  }
  const double bar_m = axis_step_m(scale, 40.0);
  const int bar_px = static_cast<int>(std::lround(bar_m * scale));
  cv::rectangle(out, cv::Rect(410, bottom - 6, bar_px, 6), kBlack, cv::FILLED);
  put_text(out, metres(bar_m) + " m", cv::Point(416 + bar_px, bottom));
}

cv::Mat no_occupied_cells() {
  cv::Mat image(120, 400, CV_8UC3, kWhite);
  cv::putText(image, "no occupied cells", cv::Point(20, 60), cv::FONT_HERSHEY_SIMPLEX, 0.8, kBlack, 2);
  return image;
}

}  // namespace

cv::Vec3b jet_colour(double share) {
  static const cv::Mat table = [] {
    cv::Mat ramp(1, 256, CV_8UC1), colours;
    for (int i = 0; i < 256; ++i) ramp.at<unsigned char>(0, i) = static_cast<unsigned char>(i);
    cv::applyColorMap(ramp, colours, cv::COLORMAP_JET);
    return colours;
  }();
  return table.at<cv::Vec3b>(0, static_cast<int>(std::lround(std::clamp(share, 0.0, 1.0) * 255.0)));
}

double axis_step_m(double scale_px_per_m, double min_px) {
  if (!std::isfinite(scale_px_per_m) || scale_px_per_m <= 0.0) throw InvalidArgument("scale_px_per_m", "must be finite and > 0");
  if (!std::isfinite(min_px) || min_px <= 0.0) throw InvalidArgument("min_px", "must be finite and > 0");
  if (!std::isfinite(min_px / scale_px_per_m)) throw InvalidArgument("scale_px_per_m", "is so small that the step overflows");
  double decade = std::pow(10.0, std::floor(std::log10(min_px / scale_px_per_m)));
  for (;; decade *= 10.0) {
    for (const double mantissa : {1.0, 2.0, 5.0}) {
      if (mantissa * decade * scale_px_per_m >= min_px) return mantissa * decade;
    }
  }
}

cv::Mat occupancy_views(const octomap::OcTree& map, ViewColouring colouring) {
  std::vector<Voxel> voxels;
  for (auto it = map.begin_leafs(), end = map.end_leafs(); it != end; ++it) {
    if (!map.isNodeOccupied(*it)) continue;
    const auto c = it.getCoordinate();
    voxels.push_back(Voxel{c.x(), c.y(), -c.z(), it.getSize(), it->getOccupancy()});
  }
  if (voxels.empty()) return no_occupied_cells();
  double n0 = 1e300, n1 = -1e300, e0 = 1e300, e1 = -1e300, u0 = 1e300, u1 = -1e300;
  for (const Voxel& x : voxels) {
    n0 = std::min(n0, x.north - x.size), n1 = std::max(n1, x.north + x.size);
    e0 = std::min(e0, x.east - x.size), e1 = std::max(e1, x.east + x.size);
    u0 = std::min(u0, x.up - x.size), u1 = std::max(u1, x.up + x.size);
  }
  // At most 900 pixels along the largest extent, whatever the map's size.
  const double scale = std::min(900.0 / std::max({n1 - n0, e1 - e0, u1 - u0}), 200.0);
  // Top view: east to the right, north up, the highest cell in front.
  const cv::Mat top = view_on_axes(voxels, ViewAxes{&Voxel::east, &Voxel::north, &Voxel::up, e0, n0, e1 - e0, n1 - n0}, scale, colouring);
  // Side view from the east: north to the right, up, the easternmost cell in front.
  const cv::Mat side = view_on_axes(voxels, ViewAxes{&Voxel::north, &Voxel::up, &Voxel::east, n0, u0, n1 - n0, u1 - u0}, scale, colouring);
  const int total_width = std::max({top.cols, side.cols, 560});
  cv::Mat out(2 * kTitleHeight + top.rows + side.rows + kLegendHeight, total_width, CV_8UC3, kWhite);
  put_text(out, "top view: east (m) to the right, north (m) up", cv::Point(5, 15), 0.45);
  top.copyTo(out(cv::Rect(0, kTitleHeight, top.cols, top.rows)));
  put_text(out, "side view from the east: north (m) to the right, up (m)", cv::Point(5, kTitleHeight + top.rows + 15), 0.45);
  side.copyTo(out(cv::Rect(0, 2 * kTitleHeight + top.rows, side.cols, side.rows)));
  draw_legend(out, scale, colouring);
  return out;
}

}  // namespace fovx
