// spec: ALG-trapezoids
// Upper and lower legs over the same columns become trapezoidal segments (§4.4.1, Fig. 4.11b).
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "fovx/fusion/line_subsets.hpp"
#include "fovx/fusion/trapezoids.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"
#include "support/tolerances.hpp"

using namespace fovx;
using fovx::test::max_abs_difference;

namespace {

std::vector<BoundaryPixel> row(int first_u, int last_u, int v) {
  std::vector<BoundaryPixel> pixels;
  for (int u = first_u; u <= last_u; ++u) pixels.push_back({u, v, false});
  return pixels;
}

std::vector<BoundaryPixel> joined(std::vector<BoundaryPixel> a, const std::vector<BoundaryPixel>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

TEST_CASE("two upper legs over one lower leg make two trapezoids, by hand", "[ALG-trapezoids][analytic]") {
  // U: v = 2 over columns 0–4, v = 6 over 5–9 (a step the distance criterion splits), and 13–14;
  // D: v = 10 over 0–9, and 11–13.
  const LineSplit U = split_into_lines(joined(joined(row(0, 4, 2), row(5, 9, 6)), row(13, 14, 3)), 1.5);
  const LineSplit D = split_into_lines(joined(row(0, 9, 10), row(11, 13, 12)), 1.5);
  REQUIRE(U.subsets.size() == 3);
  REQUIRE(D.subsets.size() == 2);
  const TrapezoidSplit t = trapezoids_from(U.subsets, D.subsets);
  REQUIRE(t.trapezoids.size() == 2);
  CHECK(t.trapezoids[0].first_u == 0);
  CHECK(t.trapezoids[0].last_u == 4);
  CHECK(max_abs_difference(t.trapezoids[0].corners_px[0], Vec2(-0.5, 2)) < 1e-12);
  CHECK(max_abs_difference(t.trapezoids[0].corners_px[1], Vec2(4.5, 2)) < 1e-12);
  CHECK(max_abs_difference(t.trapezoids[0].corners_px[2], Vec2(4.5, 10)) < 1e-12);
  CHECK(max_abs_difference(t.trapezoids[0].corners_px[3], Vec2(-0.5, 10)) < 1e-12);
  CHECK(max_abs_difference(t.trapezoids[1].corners_px[0], Vec2(4.5, 6)) < 1e-12);
  CHECK(max_abs_difference(t.trapezoids[1].corners_px[2], Vec2(9.5, 10)) < 1e-12);
  CHECK(t.single_column == 1);  // columns 13–14 against 11–13 share column 13 only
  // Legs that cross: an upper leg falling by 2 px per column below a level lower leg.
  std::vector<BoundaryPixel> falling;
  for (int u = 0; u <= 3; ++u) falling.push_back({u, 7 + 2 * u, false});
  const TrapezoidSplit crossed = trapezoids_from(split_into_lines(falling, 0.5).subsets, split_into_lines(row(0, 3, 10), 0.5).subsets);
  CHECK(crossed.trapezoids.empty());
  CHECK(crossed.crossed_legs == 1);
  CHECK(leg_row_px(Line2{Vec2(1, 1), Vec2(1, 1).normalized()}, 3.0) == fovx::test::near_exact(3.0));
}

TEST_CASE("segments lie within their legs' columns, do not overlap, and keep the upper leg above", "[ALG-trapezoids][property]") {
  rc::prop("legs from random boundary rows", [] {
    const auto random_leg_pixels = [](int v_lo, int v_hi) {
      std::vector<BoundaryPixel> pixels;
      int v = *rc::gen::inRange(v_lo, v_hi);
      for (int u = 0; u < 40; ++u) {
        if (*rc::gen::inRange(0, 8) == 0) continue;
        v = std::clamp(v + *rc::gen::element(0, 0, 1, -1, 6, -6), v_lo, v_hi);
        pixels.push_back({u, v, false});
      }
      return pixels;
    };
    const LineSplit U = split_into_lines(random_leg_pixels(0, 40), 1.5);
    const LineSplit D = split_into_lines(random_leg_pixels(60, 100), 1.5);
    const TrapezoidSplit t = trapezoids_from(U.subsets, D.subsets);
    int overlapping_pairs = 0;
    for (const auto& up : U.subsets) {
      for (const auto& down : D.subsets) {
        overlapping_pairs += std::max(up.pixels.front().u, down.pixels.front().u) <= std::min(up.pixels.back().u, down.pixels.back().u);
      }
    }
    RC_ASSERT(static_cast<int>(t.trapezoids.size()) + t.single_column + t.crossed_legs == overlapping_pairs);
    for (std::size_t i = 0; i < t.trapezoids.size(); ++i) {
      const Trapezoid& z = t.trapezoids[i];
      RC_ASSERT(z.first_u < z.last_u);
      if (i > 0) RC_ASSERT(t.trapezoids[i - 1].last_u < z.first_u);
      RC_ASSERT(z.corners_px[0].y() < z.corners_px[3].y());
      RC_ASSERT(z.corners_px[1].y() < z.corners_px[2].y());
      RC_ASSERT(z.corners_px[0].x() == z.first_u - 0.5);
      RC_ASSERT(z.corners_px[1].x() == z.last_u + 0.5);
    }
  });
}

TEST_CASE("a vertical leg is named as the upper or lower leg's direction", "[ALG-trapezoids][bad-input]") {
  const Line2 vertical{Vec2(5, 0), Vec2(0, 1)}, level{Vec2(0, 10), Vec2(1, 0)};
  // Each leg by its own name, not 'leg', the row helper's own parameter.
  CHECK(fovx::test::rejected_argument([&] { trapezoid_over(2, 6, vertical, level); }) == "upper.direction");
  CHECK(fovx::test::rejected_argument([&] { trapezoid_over(2, 6, level, vertical); }) == "lower.direction");
}

TEST_CASE("a U- or D-line fitted exactly vertical gives no leg and is named as U or D", "[ALG-trapezoids][bad-input]") {
  // Columns 0-2 at rows 0, 50, 0: s_uv = 0 and s_vv > s_uu, so the principal direction is (0, 1). A d_max of
  // 2.5 px lets them into one subset (the default 1.5 px does not).
  const std::vector<BoundaryPixel> spread{{0, 0, false}, {1, 50, false}, {2, 0, false}};
  const LineSplit vertical = split_into_lines(spread, 2.5), level = split_into_lines(row(0, 2, 100), 2.5);
  REQUIRE(vertical.subsets.size() == 1);
  REQUIRE(vertical.subsets.front().line.direction.x() == 0.0);
  CHECK(fovx::test::rejected_argument([&] { trapezoids_from(vertical.subsets, level.subsets); }) == "U");
  CHECK(fovx::test::rejected_argument([&] { trapezoids_from(level.subsets, vertical.subsets); }) == "D");
}
