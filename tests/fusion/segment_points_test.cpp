// spec: ALG-segment-points
// The buffered points inside a segment's trapezoid make its point set (§4.4.3).
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>

#include "fovx/fusion/segment_points.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;

namespace {

const Line2 kLevel2{Vec2(0, 2), Vec2::UnitX()};
const Line2 kLevel10{Vec2(0, 10), Vec2::UnitX()};

}  // namespace

TEST_CASE("points inside, on the boundary and outside a trapezoid, and a shared base goes to the first", "[ALG-segment-points][analytic]") {
  // Columns 0–4 between v = 2 and v = 10 (bases at u = −0.5 and 4.5), then columns 5–9 under a rising leg.
  const Line2 rising{Vec2(5, 6), Vec2(1, -1).normalized()};  // v = 11 − u
  const std::vector<Trapezoid> t{trapezoid_over(0, 4, kLevel2, kLevel10), trapezoid_over(5, 9, rising, kLevel10)};
  CHECK(trapezoid_contains(t[0], Vec2(2, 5)));
  CHECK(trapezoid_contains(t[0], Vec2(-0.5, 2)));  // a corner
  CHECK(trapezoid_contains(t[0], Vec2(4.5, 10)));
  CHECK_FALSE(trapezoid_contains(t[0], Vec2(2, 1.99)));
  CHECK_FALSE(trapezoid_contains(t[0], Vec2(-0.51, 5)));
  CHECK(trapezoid_contains(t[1], Vec2(8, 3.5)));  // the leg is at v = 3 there
  CHECK_FALSE(trapezoid_contains(t[1], Vec2(8, 2.5)));
  const auto members = points_of_segments(t, {Vec2(2, 5), Vec2(4.5, 7), Vec2(8, 2.5), Vec2(8, 9), Vec2(20, 5)});
  CHECK(members[0] == std::vector<int>{0, 1});  // (4.5, 7) lies on both: the first takes it
  CHECK(members[1] == std::vector<int>{3});
  // A non-finite point would belong to no segment silently; non-finite legs would contain nothing.
  using fovx::test::rejected_argument;
  CHECK(rejected_argument([&] { points_of_segments(t, {Vec2(2, 5), Vec2(NAN, 5)}); }) == "points_px[1]");
  CHECK(rejected_argument([] { trapezoid_over(0, 4, Line2{Vec2(0, NAN), Vec2::UnitX()}, kLevel10); }) == "upper.point");
  CHECK(rejected_argument([] { trapezoid_over(0, 4, kLevel2, Line2{Vec2(0, 10), Vec2(INFINITY, 0)}); }) == "lower.direction");
}

TEST_CASE("every assigned point lies inside its trapezoid, in one set only, and no point inside is left out",
          "[ALG-segment-points][property]") {
  rc::prop("random trapezoids and points", [] {
    std::vector<Trapezoid> trapezoids;
    int u = 0;
    for (int k = *rc::gen::inRange(0, 5); k > 0; --k) {
      const int first = u + *rc::gen::inRange(0, 3), last = first + *rc::gen::inRange(1, 10);
      const Line2 upper{Vec2(first, *test::uniform(0, 20)), Vec2(1, *test::uniform(-1, 1)).normalized()};
      const Line2 lower{Vec2(first, *test::uniform(30, 50)), Vec2(1, *test::uniform(-1, 1)).normalized()};
      trapezoids.push_back(trapezoid_over(first, last, upper, lower));
      u = last + (*rc::gen::inRange(0, 2) == 0 ? 0 : 1);  // neighbours may share a base
    }
    std::vector<Vec2> points;
    for (int i = *rc::gen::inRange(0, 60); i > 0; --i) points.emplace_back(*test::uniform(-2, 50), *test::uniform(-5, 60));
    const auto members = points_of_segments(trapezoids, points);
    std::vector<int> times(points.size(), 0);
    for (std::size_t s = 0; s < members.size(); ++s) {
      for (const int i : members[s]) {
        RC_ASSERT(trapezoid_contains(trapezoids[s], points[static_cast<std::size_t>(i)]));
        ++times[static_cast<std::size_t>(i)];
      }
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      const bool inside_any =
          std::any_of(trapezoids.begin(), trapezoids.end(), [&](const Trapezoid& z) { return trapezoid_contains(z, points[i]); });
      RC_ASSERT(times[i] == (inside_any ? 1 : 0));
    }
  });
}
