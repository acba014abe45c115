#include "fovx/fusion/edge_pixels.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/geometry/power_of_two_scaling.hpp"
#include "fovx/geometry/principal_components.hpp"

namespace fovx {
namespace {

// The tail's points as the principal components should see them: as given inside [2^-400, 2^400] (bit
// for bit the former result), else scaled — and, for a tiny extent, moved to the first point — by a power
// of two, so that no scatter entry overflows or vanishes (two distinct points 2e200 apart, or 1e-200
// apart, would have no axis). The direction does not change with either.
std::vector<Vec2> well_scaled(const std::vector<Vec2>& tail_px) {
  double largest = 0.0;
  for (const Vec2& p : tail_px) largest = std::max(largest, p.cwiseAbs().maxCoeff());
  std::vector<Vec2> points = tail_px;
  if (largest > 0x1p400) {
    for (Vec2& p : points) p = times_power_of_two(p, -binary_exponent(largest));
  }
  double extent = 0.0;
  for (const Vec2& p : points) extent = std::max(extent, (p - points.front()).cwiseAbs().maxCoeff());
  if (extent > 0.0 && extent < 0x1p-400) {
    const Vec2 first = points.front();
    for (Vec2& p : points) p = times_power_of_two(Vec2(p - first), -binary_exponent(extent));
  }
  return points;
}

}  // namespace

std::optional<Pixel> edge_pixel(const Vec2& q_px, int width_px, int height_px) {
  if (width_px < 1) throw InvalidArgument("width_px", "must be at least 1 (got " + std::to_string(width_px) + ")");
  if (height_px < 1) throw InvalidArgument("height_px", "must be at least 1 (got " + std::to_string(height_px) + ")");
  if (!q_px.allFinite()) return std::nullopt;
  const double u = std::floor(q_px.x() + 0.5), v = std::floor(q_px.y() + 0.5);
  if (u < 0 || v < 0 || u >= width_px || v >= height_px) return std::nullopt;
  return Pixel{static_cast<int>(u), static_cast<int>(v)};
}

std::optional<SearchAxisChoice> search_axis(const std::vector<Vec2>& tail_px) {
  require_finite_each(tail_px, "tail_px");
  if (tail_px.size() < 2) return std::nullopt;
  const PrincipalComponents<2> pca = principal_components(well_scaled(tail_px));
  if (!(pca.eigenvalues(0) > 0.0)) return std::nullopt;
  const Vec2 direction = pca.eigenvectors.col(0);
  const double beta = std::atan2(std::abs(direction.y()), std::abs(direction.x()));
  // β ≤ 45° exactly in the tie: |d_y| ≤ |d_x| rather than a rounded angle.
  const SearchAxis axis = std::abs(direction.y()) <= std::abs(direction.x()) ? SearchAxis::columns : SearchAxis::rows;
  return SearchAxisChoice{axis, beta};
}

ColumnSearchResult column_search(const cv::Mat& edges, const std::vector<Pixel>& seeds) {
  if (edges.empty() || edges.type() != CV_8UC1) throw InvalidArgument("edges", "must be a non-empty CV_8U image");
  const auto seed_name = [](std::size_t k) { return "seeds[" + std::to_string(k) + "]"; };
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    const Pixel& s = seeds[k];
    if (s.u < 0 || s.v < 0 || s.u >= edges.cols || s.v >= edges.rows) {
      throw InvalidArgument(seed_name(k), "(" + std::to_string(s.u) + ", " + std::to_string(s.v) + ") lies outside the image");
    }
  }
  // The search runs in column order; the seeds keep their given indices for the messages.
  std::vector<std::size_t> order(seeds.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return seeds[a].u < seeds[b].u; });
  ColumnSearchResult result;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Pixel& s = seeds[order[i]];
    if (i > 0 && seeds[order[i - 1]].u == s.u) {
      throw InvalidArgument(seed_name(order[i]), "lies in column " + std::to_string(s.u) + " as " + seed_name(order[i - 1]) +
                                                     " does: a column holds one seed (ERR-4.13)");
    }
    const auto edge = [&](int v) { return edges.at<unsigned char>(v, s.u) != 0; };
    if (edge(s.v)) {
      ++result.seeds_on_edges;
      continue;
    }
    int up = s.v - 1;
    while (up >= 0 && !edge(up)) --up;
    int down = s.v + 1;
    while (down < edges.rows && !edge(down)) ++down;
    result.U.push_back(up >= 0 ? BoundaryPixel{s.u, up, false} : BoundaryPixel{s.u, 0, true});
    result.D.push_back(down < edges.rows ? BoundaryPixel{s.u, down, false} : BoundaryPixel{s.u, edges.rows - 1, true});
  }
  return result;
}

}  // namespace fovx
