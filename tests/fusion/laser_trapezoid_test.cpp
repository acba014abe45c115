// spec: ALG-laser-trapezoid
// The smallest trapezoid with bases along the search axis around a segment's projected laser points.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/fusion/laser_trapezoid.hpp"
#include "fovx/fusion/trapezoids.hpp"
#include "support/geometry_generators.hpp"
#include "support/tolerances.hpp"

using namespace fovx;

TEST_CASE("the least trapezoid around five points, by hand", "[ALG-laser-trapezoid][analytic]") {
  // Bases at u = 0 and 10 (u_mid = 5). From above (smaller v) the hull runs (0, 2) – (4, 1) – (10, 3): the
  // edge over u = 5 is (4, 1) – (10, 3). From below it runs (0, 6) – (10, 8) directly.
  const auto t = minimal_laser_trapezoid({{0, 2}, {4, 1}, {10, 3}, {0, 6}, {10, 8}, {5, 4}});
  REQUIRE(t);
  CHECK(t->u_min == 0);
  CHECK(t->u_max == 10);
  CHECK(leg_row_px(t->upper, 4.0) == fovx::test::near_exact(1.0));
  CHECK(leg_row_px(t->upper, 10.0) == fovx::test::near_exact(3.0));
  CHECK(leg_row_px(t->lower, 0.0) == fovx::test::near_exact(6.0));
  CHECK(leg_row_px(t->lower, 10.0) == fovx::test::near_exact(8.0));
  // All on one column: horizontal legs through the extremes.
  const auto column = minimal_laser_trapezoid({{3, 5}, {3, 1}, {3, 4}});
  REQUIRE(column);
  CHECK(leg_row_px(column->upper, 3.0) == 1.0);
  CHECK(leg_row_px(column->lower, 3.0) == 5.0);
  CHECK_FALSE(minimal_laser_trapezoid({}));
  CHECK_THROWS_WITH(minimal_laser_trapezoid({{0, 0}, {1, NAN}}), Catch::Contains("'points_px[1]'"));
}

TEST_CASE("the legs hold every point, and no pair of points gives a narrower trapezoid at u_mid", "[ALG-laser-trapezoid][property]") {
  rc::prop("random projected points", [] {
    std::vector<Vec2> points;
    for (int i = *rc::gen::inRange(2, 30); i > 0; --i) points.emplace_back(*test::uniform(0, 100), *test::uniform(0, 50));
    const auto t = minimal_laser_trapezoid(points);
    RC_ASSERT(t.has_value());
    const double u_mid = 0.5 * (t->u_min + t->u_max);
    for (const Vec2& p : points) {
      RC_ASSERT(leg_row_px(t->upper, p.x()) <= p.y() + 1e-9);
      RC_ASSERT(leg_row_px(t->lower, p.x()) >= p.y() - 1e-9);
    }
    // Any line through two points that bounds the set from one side is no closer to it at u_mid.
    for (const Vec2& a : points) {
      for (const Vec2& b : points) {
        if (!(b.x() > a.x())) continue;
        const Line2 line{a, (b - a).normalized()};
        const bool below_all =
            std::all_of(points.begin(), points.end(), [&](const Vec2& p) { return leg_row_px(line, p.x()) <= p.y() + 1e-9; });
        const bool above_all =
            std::all_of(points.begin(), points.end(), [&](const Vec2& p) { return leg_row_px(line, p.x()) >= p.y() - 1e-9; });
        if (below_all) RC_ASSERT(leg_row_px(line, u_mid) <= leg_row_px(t->upper, u_mid) + 1e-9);
        if (above_all) RC_ASSERT(leg_row_px(line, u_mid) >= leg_row_px(t->lower, u_mid) - 1e-9);
      }
    }
  });
}

TEST_CASE("a leg to a far point has the direction it has, not the zero vector", "[ALG-laser-trapezoid][bad-input]") {
  // (1e308, 0) − (0, 0) has a squared norm beyond the doubles: normalised as Eigen's normalized() does,
  // the legs' directions were (0, 0), and the trapezoid was rejected as vertical.
  const auto t = minimal_laser_trapezoid({Vec2(0, 0), Vec2(1e308, 0), Vec2(0, 1), Vec2(1e308, 1)});
  REQUIRE(t.has_value());
  CHECK(t->upper.direction == Vec2(1, 0));
  CHECK(t->lower.direction == Vec2(1, 0));
  CHECK(leg_row_px(t->upper, 5e307, "upper") == 0.0);
  CHECK(leg_row_px(t->lower, 5e307, "lower") == 1.0);
}
