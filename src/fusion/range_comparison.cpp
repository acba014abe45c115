#include "fovx/fusion/range_comparison.hpp"

#include <algorithm>
#include <cmath>

#include "fovx/core/invalid_argument.hpp"

namespace fovx {
namespace {

constexpr double kBinM = 0.001;

struct Box {
  double u_min = INFINITY, u_max = -INFINITY, v_min = INFINITY, v_max = -INFINITY;
};

Box ideal_bounds(const SurfacePolygon& polygon) {
  Box box;
  for (const PolygonCorner& c : polygon.corners) {
    box.u_min = std::min(box.u_min, c.q_ideal_px.x());
    box.u_max = std::max(box.u_max, c.q_ideal_px.x());
    box.v_min = std::min(box.v_min, c.q_ideal_px.y());
    box.v_max = std::max(box.v_max, c.q_ideal_px.y());
  }
  return box;
}

void require_size(const cv::Mat& image, const cv::Mat& like, const char* argument) {
  if (image.size() != like.size()) throw InvalidArgument(argument, "must have the size of approximated_m");
}

}  // namespace

cv::Mat polygon_range_image(const std::vector<SurfacePolygon>& polygons, const PixelGrid& grid, int width_px, int height_px,
                            double max_range_m) {
  if (grid.ray_c.size() != static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px)) {
    throw InvalidArgument("grid", "must hold width_px × height_px pixels");
  }
  cv::Mat range(height_px, width_px, CV_32FC1, cv::Scalar(NAN));
  for (const SurfacePolygon& polygon : polygons) {
    const Box box = ideal_bounds(polygon);
    for (std::size_t i = 0; i < grid.ray_c.size(); ++i) {
      const Vec2& q = grid.q_ideal_px[i];
      if (q.x() < box.u_min || q.x() > box.u_max || q.y() < box.v_min || q.y() > box.v_max) continue;
      const auto r = polygon_range_m(polygon, q, grid.ray_c[i]);
      if (!r || *r > max_range_m) continue;
      float& cell = range.ptr<float>(static_cast<int>(i) / width_px)[static_cast<int>(i) % width_px];
      if (std::isnan(cell) || *r < cell) cell = static_cast<float>(*r);
    }
  }
  return range;
}

void RangeErrorHistogram::add(double error_m) {
  const double bin = std::ceil(std::abs(error_m) / kBinM);
  const auto index = static_cast<std::size_t>(std::min(bin, static_cast<double>(bins_.size() - 1)));
  ++bins_[index];
  ++count_;
}

void RangeErrorHistogram::add(const RangeErrorHistogram& other) {
  for (std::size_t i = 0; i < bins_.size(); ++i) bins_[i] += other.bins_[i];
  count_ += other.count_;
}

double RangeErrorHistogram::quantile_m(double q) const {
  if (count_ == 0) return NAN;
  const auto needed = static_cast<long long>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_)));
  long long seen = 0;
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    seen += bins_[i];
    if (seen >= std::max(needed, 1LL)) return i + 1 == bins_.size() ? INFINITY : static_cast<double>(i) * kBinM;
  }
  return INFINITY;
}

double RangeErrorHistogram::share_within(double limit_m) const {
  if (count_ == 0) return NAN;
  const auto last = static_cast<std::size_t>(std::llround(limit_m / kBinM));
  long long within = 0;
  for (std::size_t i = 0; i <= last && i < bins_.size(); ++i) within += bins_[i];
  return static_cast<double>(within) / static_cast<double>(count_);
}

RangeComparison compare_ranges(const cv::Mat& approximated_m, const cv::Mat& true_m, const cv::Mat& laser_reach) {
  require_size(true_m, approximated_m, "true_m");
  require_size(laser_reach, approximated_m, "laser_reach");
  RangeComparison c;
  c.pixels = static_cast<long long>(approximated_m.total());
  for (int v = 0; v < approximated_m.rows; ++v) {
    const float* a = approximated_m.ptr<float>(v);
    const float* t = true_m.ptr<float>(v);
    const auto* reach = laser_reach.ptr<unsigned char>(v);
    for (int u = 0; u < approximated_m.cols; ++u) {
      if (std::isnan(a[u])) continue;
      ++c.covered;
      if (reach[u] == 0) ++c.covered_beyond_laser;
      if (std::isnan(t[u]))
        ++c.against_sky;
      else
        c.errors.add(static_cast<double>(a[u]) - static_cast<double>(t[u]));
    }
  }
  return c;
}

}  // namespace fovx
