#include "fusion/trapezoids.hpp"

#include <algorithm>

#include "core/invalid_argument.hpp"

namespace fovx {

double leg_row_px(const Line2& leg, double u) {
  if (leg.direction.x() == 0.0) throw InvalidArgument("leg", "is vertical: it has no row at a column");
  return leg.point.y() + (u - leg.point.x()) * leg.direction.y() / leg.direction.x();
}

TrapezoidSplit trapezoids_from(const std::vector<LineSubset>& upper, const std::vector<LineSubset>& lower) {
  TrapezoidSplit split;
  for (const LineSubset& up : upper) {
    for (const LineSubset& down : lower) {
      const int first = std::max(up.pixels.front().u, down.pixels.front().u);
      const int last = std::min(up.pixels.back().u, down.pixels.back().u);
      if (last < first) continue;
      if (last == first) {
        ++split.single_column;
        continue;
      }
      const double left = first - 0.5, right = last + 0.5;
      const Trapezoid t{first, last, up.line, down.line,
                        {Vec2(left, leg_row_px(up.line, left)), Vec2(right, leg_row_px(up.line, right)),
                         Vec2(right, leg_row_px(down.line, right)), Vec2(left, leg_row_px(down.line, left))}};
      // The upper leg must stay above the lower one (smaller v) at both bases, hence in between.
      if (!(t.corners_px[0].y() < t.corners_px[3].y() && t.corners_px[1].y() < t.corners_px[2].y())) {
        ++split.crossed_legs;
        continue;
      }
      split.trapezoids.push_back(t);
    }
  }
  std::stable_sort(split.trapezoids.begin(), split.trapezoids.end(),
            [](const Trapezoid& a, const Trapezoid& b) { return a.first_u < b.first_u; });
  return split;
}

}  // namespace fovx
