#include "fovx/fusion/laser_trapezoid.hpp"

#include <algorithm>

#include "fovx/core/require.hpp"
#include "fovx/geometry/unit_vector.hpp"

namespace fovx {
namespace {

double cross(const Vec2& o, const Vec2& a, const Vec2& b) { return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x()); }

// The hull chain that bounds the points (sorted by u, then v) from smaller v when sign = 1, from larger v
// when sign = −1 (Andrew's monotone chain).
std::vector<Vec2> hull_chain(const std::vector<Vec2>& sorted, double sign) {
  std::vector<Vec2> chain;
  for (const Vec2& p : sorted) {
    while (chain.size() >= 2 && sign * cross(chain[chain.size() - 2], chain.back(), p) <= 0.0) chain.pop_back();
    chain.push_back(p);
  }
  return chain;
}

Line2 chain_edge_over(const std::vector<Vec2>& chain, double u_mid) {
  std::size_t k = 1;
  while (k + 1 < chain.size() && chain[k].x() < u_mid) ++k;
  return Line2{chain[k - 1], unit_vector(Vec2(chain[k] - chain[k - 1]))};
}

}  // namespace

std::optional<LaserTrapezoid> minimal_laser_trapezoid(const std::vector<Vec2>& points_px) {
  if (points_px.empty()) return std::nullopt;
  require_finite_each(points_px, "points_px");
  std::vector<Vec2> sorted = points_px;
  std::sort(sorted.begin(), sorted.end(), [](const Vec2& a, const Vec2& b) { return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y(); });
  LaserTrapezoid t{sorted.front().x(), sorted.back().x(), {}, {}};
  if (t.u_min == t.u_max) {
    t.upper = Line2{sorted.front(), Vec2::UnitX()};
    t.lower = Line2{sorted.back(), Vec2::UnitX()};
    return t;
  }
  const double u_mid = 0.5 * (t.u_min + t.u_max);
  t.upper = chain_edge_over(hull_chain(sorted, 1.0), u_mid);
  t.lower = chain_edge_over(hull_chain(sorted, -1.0), u_mid);
  return t;
}

}  // namespace fovx
