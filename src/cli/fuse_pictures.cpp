#include "fovx/cli/fuse_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <opencv2/imgproc.hpp>

#include "fovx/map/map_view.hpp"

namespace fovx::cli {
namespace {

const cv::Scalar kRed(0, 0, 255), kBlue(255, 0, 0), kGreen(0, 200, 0), kYellow(0, 230, 255), kGrey(150, 150, 150);

cv::Mat colour_copy(const cv::Mat& grey) {
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

// An edge-image point on the full-resolution picture (ALG-pyramid-camera: pixel u' sits on u = 2u').
cv::Point full_resolution(const Vec2& q_edge_px) {
  return cv::Point(static_cast<int>(std::lround(2.0 * q_edge_px.x())), static_cast<int>(std::lround(2.0 * q_edge_px.y())));
}

void mark(cv::Mat& image, const Vec2& q_edge_px, const cv::Scalar& colour) {
  const cv::Point p = full_resolution(q_edge_px);
  cv::rectangle(image, cv::Rect(p.x - 1, p.y - 1, 2, 2), colour, cv::FILLED);
}

void caption(cv::Mat& image, const std::string& text) {
  cv::putText(image, text, cv::Point(8, 18), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(image, text, cv::Point(8, 18), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

void mark_boundary(cv::Mat& image, const std::vector<BoundaryPixel>& pixels, SearchAxis axis, const cv::Scalar& colour) {
  for (const BoundaryPixel& b : pixels) {
    if (!b.border) mark(image, search_coordinates(Vec2(b.u, b.v), axis), colour);
  }
}

// A vertical bar from colour(0) at the bottom to colour(1) at the top, labelled in metres.
cv::Mat with_colour_bar(const cv::Mat& picture, const std::function<cv::Vec3b(double)>& colour, double max_m, const std::string& label) {
  const int bar = 90;
  cv::Mat out(picture.rows, picture.cols + bar, CV_8UC3, cv::Scalar(255, 255, 255));
  picture.copyTo(out(cv::Rect(0, 0, picture.cols, picture.rows)));
  const int top = 30, bottom = picture.rows - 30;
  for (int y = top; y <= bottom; ++y) {
    const cv::Vec3b c = colour(static_cast<double>(bottom - y) / (bottom - top));
    cv::line(out, cv::Point(picture.cols + 10, y), cv::Point(picture.cols + 30, y), cv::Scalar(c[0], c[1], c[2]));
  }
  for (int k = 0; k <= 4; ++k) {
    const int y = bottom - k * (bottom - top) / 4;
    char text[32];
    std::snprintf(text, sizeof text, "%.1f m", max_m * k / 4.0);
    cv::putText(out, text, cv::Point(picture.cols + 34, y + 4), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  cv::putText(out, label, cv::Point(picture.cols + 6, 18), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  return out;
}

cv::Vec3b grey_of(double share) {
  const auto g = static_cast<unsigned char>(std::lround(255.0 - 200.0 * std::clamp(share, 0.0, 1.0)));
  return cv::Vec3b(g, g, g);
}

}  // namespace

cv::Mat scan_and_edges_picture(const cv::Mat& grey, const Snapshot& snapshot) {
  cv::Mat image = colour_copy(grey);
  const SearchAxis axis = snapshot.segmentation.axis.axis;
  mark_boundary(image, snapshot.segmentation.search.U, axis, kBlue);
  mark_boundary(image, snapshot.segmentation.search.D, axis, kGreen);
  for (const ProjectedBeam& beam : snapshot.projected.tail) mark(image, beam.q_px, kRed);
  caption(image, "Fig. 4.29a: latest scan (red), edge pixels above (blue) and below (green)");
  return image;
}

cv::Mat trapezoids_picture(const cv::Mat& grey, const Snapshot& snapshot) {
  cv::Mat image = colour_copy(grey);
  for (const SnapshotSegment& segment : snapshot.approximation.segments) {
    std::vector<cv::Point> corners;
    for (const Vec2& c : segment.corners_px) corners.push_back(full_resolution(c));
    cv::polylines(image, corners, true, segment.plane >= 0 ? kYellow : kGrey, 1, cv::LINE_AA);
  }
  caption(image, "Fig. 4.29b: segments with a plane (yellow), removed (grey)");
  return image;
}

cv::Mat buffer_picture(const cv::Mat& grey, const Snapshot& snapshot) {
  cv::Mat image = colour_copy(grey);
  if (snapshot.projected.buffer.empty()) return image;
  const int newest = snapshot.projected.tail.empty() ? snapshot.projected.buffer.back().scan : snapshot.projected.tail.front().scan;
  const int oldest = snapshot.projected.buffer.front().scan;
  for (auto it = snapshot.projected.buffer.rbegin(); it != snapshot.projected.buffer.rend(); ++it) {
    const double age = newest == oldest ? 0.0 : static_cast<double>(newest - it->scan) / (newest - oldest);
    mark(image, it->q_px, cv::Scalar(0, 230.0 * age, 255));
  }
  caption(image, "Fig. 4.30a: buffered scans, latest red, oldest yellow");
  return image;
}

cv::Mat range_picture(const cv::Mat& range_m, double max_range_m) {
  cv::Mat image(range_m.rows, range_m.cols, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int v = 0; v < range_m.rows; ++v) {
    for (int u = 0; u < range_m.cols; ++u) {
      const float r = range_m.at<float>(v, u);
      if (!std::isnan(r)) image.at<cv::Vec3b>(v, u) = grey_of(r / max_range_m);
    }
  }
  caption(image, "Fig. 4.30b: range of the polygons");
  return with_colour_bar(image, grey_of, max_range_m, "range");
}

cv::Mat range_error_picture(const cv::Mat& approximated_m, const cv::Mat& true_m, double max_error_m) {
  cv::Mat image(approximated_m.rows, approximated_m.cols, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int v = 0; v < approximated_m.rows; ++v) {
    for (int u = 0; u < approximated_m.cols; ++u) {
      const float a = approximated_m.at<float>(v, u), t = true_m.at<float>(v, u);
      if (std::isnan(a)) continue;
      image.at<cv::Vec3b>(v, u) = std::isnan(t) ? cv::Vec3b(255, 0, 255) : jet_colour(std::abs(a - t) / max_error_m);
    }
  }
  caption(image, "range error against the truth (magenta: no true surface)");
  return with_colour_bar(image, jet_colour, max_error_m, "|error|");
}

}  // namespace fovx::cli
