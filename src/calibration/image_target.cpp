#include "fovx/calibration/image_target.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "fovx/core/invalid_argument.hpp"

namespace fovx {
namespace {

// Mean grey level just outside side p→q of a triangle with centroid g (three samples along the side).
double outside_grey(const cv::Mat& grey, const cv::Point2f& p, const cv::Point2f& q, const cv::Point2f& g, double probe_px) {
  const cv::Point2f along = q - p;
  cv::Point2f normal(-along.y, along.x);
  normal *= static_cast<float>(1.0 / std::max(1e-6, static_cast<double>(std::hypot(normal.x, normal.y))));
  if ((0.5f * (p + q) - g).dot(normal) < 0) normal = -normal;
  double sum = 0.0;
  int n = 0;
  for (const float t : {0.3f, 0.5f, 0.7f}) {
    const cv::Point2f s = p + t * along + static_cast<float>(probe_px) * normal;
    const int x = static_cast<int>(std::lround(s.x)), y = static_cast<int>(std::lround(s.y));
    if (x < 0 || y < 0 || x >= grey.cols || y >= grey.rows) return -1.0;
    sum += grey.at<unsigned char>(y, x);
    ++n;
  }
  return sum / n;
}

// The smallest interior angle of a triangle, degrees.
double smallest_angle_deg(const std::vector<cv::Point2f>& t) {
  double smallest = 180.0;
  for (std::size_t k = 0; k < 3; ++k) {
    const cv::Point2f u = t[(k + 1) % 3] - t[k], v = t[(k + 2) % 3] - t[k];
    const double lengths = static_cast<double>(std::hypot(u.x, u.y)) * static_cast<double>(std::hypot(v.x, v.y));
    const double cosine = static_cast<double>(u.dot(v)) / std::max(1e-9, lengths);
    smallest = std::min(smallest, std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / std::numbers::pi);
  }
  return smallest;
}

}  // namespace

std::optional<ImageCorners> image_target_corners(const cv::Mat& grey, const DistortionCoefficients& distortion,
                                                 const Vec2& principal_point_px, const CornerSearch& search, std::string& why_not) {
  if (grey.empty() || grey.type() != CV_8UC1) throw InvalidArgument("grey", "must be a non-empty 8-bit grey image");
  cv::Mat dark;
  const double threshold = cv::threshold(grey, dark, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(dark, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  std::optional<std::vector<cv::Point2f>> best;
  double best_area = 0.0;
  for (const auto& contour : contours) {
    const double area = cv::contourArea(contour);
    if (area < search.min_area_px2 || area <= best_area) continue;
    std::vector<cv::Point> polygon;
    cv::approxPolyDP(contour, polygon, 0.03 * cv::arcLength(contour, true), true);
    if (polygon.size() != 3 || !cv::isContourConvex(polygon)) continue;
    if (area < search.min_fill * cv::contourArea(polygon)) continue;
    std::vector<cv::Point2f> corners(polygon.begin(), polygon.end());
    const cv::Point2f g = (corners[0] + corners[1] + corners[2]) / 3.0f;
    bool bright_surround = true;
    for (std::size_t k = 0; k < 3; ++k) {
      bright_surround = bright_surround && outside_grey(grey, corners[k], corners[(k + 1) % 3], g, search.border_probe_px) > threshold;
    }
    if (!bright_surround) continue;
    best = corners;
    best_area = area;
  }
  if (!best) {
    why_not = "no dark triangle with a bright border of at least " + std::to_string(static_cast<int>(search.min_area_px2)) + " px²";
    return std::nullopt;
  }
  if (const double angle = smallest_angle_deg(*best); angle < search.min_corner_angle_deg) {
    why_not = "degenerate view: the triangle's smallest angle in the image is " + std::to_string(angle) + " deg (at least " +
              std::to_string(search.min_corner_angle_deg) + " deg): the target is seen nearly edge-on";
    return std::nullopt;
  }
  const int w = search.subpixel_window_px;
  cv::cornerSubPix(grey, *best, cv::Size(w, w), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-3));
  std::array<Vec2, 3> ideal;
  for (int k = 0; k < 3; ++k) {
    ideal[static_cast<std::size_t>(k)] =
        undistort(distortion, principal_point_px, Vec2((*best)[static_cast<std::size_t>(k)].x, (*best)[static_cast<std::size_t>(k)].y));
  }
  std::sort(ideal.begin(), ideal.end(), [](const Vec2& p, const Vec2& q) { return p.y() < q.y(); });
  ImageCorners out;
  out.a_px = ideal[0];
  out.b_px = ideal[1].x() < ideal[2].x() ? ideal[1] : ideal[2];
  out.c_px = ideal[1].x() < ideal[2].x() ? ideal[2] : ideal[1];
  out.area_px2 = best_area;
  return out;
}

}  // namespace fovx
