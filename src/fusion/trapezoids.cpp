#include "fovx/fusion/trapezoids.hpp"

#include <algorithm>
#include <string>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {

double leg_row_px(const Line2& leg, double u, std::string_view argument) {
  // Also a leg whose points are so far apart that the normalised direction's u underflows to 0.
  if (leg.direction.x() == 0.0) throw InvalidArgument(std::string(argument), "is vertical: the leg has no row at a column");
  return leg.point.y() + (u - leg.point.x()) * leg.direction.y() / leg.direction.x();
}

Trapezoid trapezoid_over(int first_u, int last_u, const Line2& upper, const Line2& lower) {
  require_finite(upper.point, "upper.point");
  require_finite(upper.direction, "upper.direction");
  require_finite(lower.point, "lower.point");
  require_finite(lower.direction, "lower.direction");
  const double left = first_u - 0.5, right = last_u + 0.5;
  return Trapezoid{first_u,
                   last_u,
                   upper,
                   lower,
                   {Vec2(left, leg_row_px(upper, left, "upper.direction")), Vec2(right, leg_row_px(upper, right, "upper.direction")),
                    Vec2(right, leg_row_px(lower, right, "lower.direction")), Vec2(left, leg_row_px(lower, left, "lower.direction"))}};
}

namespace {

// A leg needs a row at every column. A line fitted exactly vertical has none; it needs pixels of a few
// columns spread over many rows, which a max_distance_px above the default lets into one subset (the
// spec leaves such a leg undefined, so it is refused under the input's name).
void require_leg_not_vertical(const LineSubset& subset, const char* name) {
  if (subset.line.direction.x() != 0.0) return;
  throw InvalidArgument(name, "the line fitted to its pixels in columns " + std::to_string(subset.pixels.front().u) + "-" +
                                  std::to_string(subset.pixels.back().u) + " is vertical: a leg needs a row at every column");
}

}  // namespace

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
      require_leg_not_vertical(up, "U");
      require_leg_not_vertical(down, "D");
      const Trapezoid t = trapezoid_over(first, last, up.line, down.line);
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
