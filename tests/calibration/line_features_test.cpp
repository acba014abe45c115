// The point-to-line distance (EQ-3.1), the projection onto the regression line (EQ-3.3) and the
// regression line itself (ALG-regression-line).
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <cmath>
#include "fovx/calibration/line_features.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"
#include "support/tolerances.hpp"

using namespace fovx;
using fovx::test::uniform;
using fovx::test::vec3_in;

namespace {

rc::Gen<Vec2> vec2_in(double lo, double hi) {
  return rc::gen::apply([](double x, double y) { return Vec2(x, y); }, uniform(lo, hi), uniform(lo, hi));
}

}  // namespace

TEST_CASE("a point's distance from an image line by hand", "[EQ-3.1][analytic]") {
  CHECK(point_line_distance_px(Vec2(0, 0), Vec2(10, 0), Vec2(3, 4)) == fovx::test::near_exact(4.0));
  CHECK(signed_point_line_distance_px(Vec2(0, 0), Vec2(10, 0), Vec2(3, 4)) == fovx::test::near_exact(4.0));  // below: right of a→b
  CHECK(signed_point_line_distance_px(Vec2(10, 0), Vec2(0, 0), Vec2(3, 4)) == fovx::test::near_exact(-4.0));
  // The 3-4-5 line through (0, 0) and (4, 3): the point (3, -4) lies 5 px off it.
  CHECK(point_line_distance_px(Vec2(0, 0), Vec2(4, 3), Vec2(3, -4)) == fovx::test::near_exact(5.0));
  CHECK(point_line_distance_px(Vec2(1, 1), Vec2(2, 2), Vec2(5, 5)) == Approx(0.0).margin(1e-12));
  CHECK(test::rejected_argument([] { point_line_distance_px(Vec2(1, 1), Vec2(1, 1), Vec2(0, 0)); }) == "b");
}

TEST_CASE("the distance is symmetric in a and b and invariant along the line", "[EQ-3.1][property]") {
  rc::prop("random lines and points", [] {
    const Vec2 a = *vec2_in(-500, 500), b = *vec2_in(-500, 500), e = *vec2_in(-500, 500);
    RC_PRE((a - b).norm() > 1.0);
    const double d = point_line_distance_px(a, b, e);
    RC_ASSERT(std::abs(d - point_line_distance_px(b, a, e)) < 1e-9);
    RC_ASSERT(std::abs(signed_point_line_distance_px(a, b, e) + signed_point_line_distance_px(b, a, e)) < 1e-9);
    const Vec2 moved = e + *uniform(-3, 3) * (b - a);
    RC_ASSERT(std::abs(point_line_distance_px(a, b, moved) - d) < 1e-7);
  });
}

TEST_CASE("the foot of the perpendicular by hand", "[EQ-3.3][analytic]") {
  CHECK(projection_onto_line(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(3, 4, 5)).isApprox(Vec3(3, 0, 0)));
  CHECK(projection_onto_line(Vec3(1, 1, 0), Vec3(1, 1, 0), Vec3(3, 1, 7)).isApprox(Vec3(2, 2, 0)));
  CHECK(test::rejected_argument([] { projection_onto_line(Vec3::Zero(), Vec3::Zero(), Vec3::Ones()); }) == "n");
}

TEST_CASE("the foot of the perpendicular where n·n or n·(u − m0) leaves the doubles, by hand", "[EQ-3.3][bad-input]") {
  // n = (1e308, 0, 0): n·n overflows (the answer was 'a non-finite E'); the line is the x axis.
  CHECK(projection_onto_line(Vec3::Zero(), Vec3(1e308, 0, 0), Vec3(3, 4, 5)) == Vec3(3, 0, 0));
  // n = (1e-200, 1e-200, 0): n·n underflows to 0 (n was rejected as the zero vector); the line is the
  // diagonal x = y, and (3, 1, 7) has its foot at (2, 2, 0), up to the rounding of 1/√2 (a few ulps).
  CHECK((projection_onto_line(Vec3::Zero(), Vec3(1e-200, 1e-200, 0), Vec3(3, 1, 7)) - Vec3(2, 2, 0)).norm() < 1e-14);
  // n·n = 1e300 is a double, n·(u − m0) = 1e350 is not (E was infinite): u lies on the line.
  CHECK(projection_onto_line(Vec3::Zero(), Vec3(1e150, 0, 0), Vec3(1e200, 0, 0)) == Vec3(1e200, 0, 0));
}

TEST_CASE("the projection lies on the line, orthogonally, idempotently, whatever n's length", "[EQ-3.3][property]") {
  rc::prop("random lines and points", [] {
    const Vec3 m0 = *vec3_in(-10, 10), n = *vec3_in(-1, 1), u = *vec3_in(-10, 10);
    RC_PRE(n.norm() > 0.1);
    const Vec3 E = projection_onto_line(m0, n, u);
    RC_ASSERT((E - m0).cross(n).norm() < 1e-9);
    RC_ASSERT(std::abs((u - E).dot(n)) < 1e-9);
    RC_ASSERT((projection_onto_line(m0, n, E) - E).norm() < 1e-9);
    RC_ASSERT((projection_onto_line(m0, -3.0 * n, u) - E).norm() < 1e-9);
  });
}

TEST_CASE("the regression line of points on a line is that line", "[ALG-regression-line][analytic]") {
  const Line3 line = regression_line({Vec3(1, 2, 3), Vec3(2, 2, 3), Vec3(4, 2, 3)});
  CHECK(line.m0.isApprox(Vec3(7.0 / 3, 2, 3)));
  CHECK(line.n.isApprox(Vec3(1, 0, 0)));
  // Points ±0.1 off a line along y: the line goes through their mean along y.
  const Line3 noisy = regression_line({Vec3(0.1, 0, 0), Vec3(-0.1, 1, 0), Vec3(0.1, 2, 0), Vec3(-0.1, 3, 0)});
  CHECK(noisy.m0.isApprox(Vec3(0, 1.5, 0)));
  CHECK(std::abs(noisy.n.y()) > 0.99);
  CHECK(test::rejected_argument([] { regression_line({Vec3::Ones()}); }) == "points");
  CHECK(test::rejected_argument([] { regression_line({Vec3::Ones(), Vec3::Ones()}); }) == "points");
}

TEST_CASE("the regression line moves with the points and no direction fits them better", "[ALG-regression-line][property]") {
  rc::prop("random point sets and rigid motions", [] {
    const int count = *rc::gen::inRange(3, 20);
    std::vector<Vec3> points;
    const Vec3 direction = Vec3(*uniform(-1, 1), *uniform(-1, 1), 1).normalized();
    for (int i = 0; i < count; ++i) points.push_back(i * 0.1 * direction + 0.01 * *vec3_in(-1, 1));
    const Line3 line = regression_line(points);
    const Mat4 T = *test::any_rigid_transform();
    std::vector<Vec3> moved;
    for (const Vec3& p : points) moved.push_back(transform_point(T, p));
    const Line3 moved_line = regression_line(moved);
    RC_ASSERT((moved_line.m0 - transform_point(T, line.m0)).norm() < 1e-9);
    RC_ASSERT((moved_line.n - T.topLeftCorner<3, 3>() * line.n).norm() < 1e-6);
    const auto residual = [&](const Vec3& n) {
      double s = 0;
      for (const Vec3& p : points) s += (p - line.m0).cross(n).squaredNorm();
      return s;
    };
    RC_ASSERT(residual(line.n) <= residual((line.n + 0.05 * *vec3_in(-1, 1)).normalized()) + 1e-12);
  });
}

TEST_CASE("eq. 3.3 keeps a range error's sideways component, the beam's meeting with the line does not", "[ERR-3.5][analytic]") {
  // The target's line z = 2 m in the scan plane; the beam at φ = 0.3 rad meets it at x = 2·tan 0.3.
  // A range 5 cm too long puts U0 at (r + 0.05)(sin φ, 0, cos φ); its foot on the line keeps
  // x = (r + 0.05)·sin φ: 0.05·sin 0.3 = 1.48 cm beside the true crossing.
  const double phi = 0.3, r = 2.0 / std::cos(phi);
  const Vec3 truth(2.0 * std::tan(phi), 0, 2.0);
  const Vec3 u0 = (r + 0.05) * Vec3(std::sin(phi), 0, std::cos(phi));
  const Vec3 foot = projection_onto_line(Vec3(0, 0, 2), Vec3(1, 0, 0), u0);
  CHECK((foot - truth).norm() == Approx(0.05 * std::sin(phi)).epsilon(1e-9));
  // The beam's own meeting with the line is the true crossing, whatever the range error: by hand, and
  // as the option beam_meeting_line computes it.
  const Vec3 beam = u0.normalized();
  const Vec3 on_beam = (2.0 / beam.z()) * beam;
  CHECK((on_beam - truth).norm() < 1e-12);
  CHECK((beam_meeting_line(Line3{Vec3(0, 0, 2), Vec3(1, 0, 0)}, u0) - truth).norm() < 1e-12);
  CHECK(test::rejected_argument([] { beam_meeting_line(Line3{Vec3(0, 0, 2), Vec3(0, 0, 1)}, Vec3(0, 0, 3)); }) == "p_l");
}

TEST_CASE("a point's distance from a line through far or very close corners is the distance it has", "[EQ-3.1][bad-input]") {
  // ‖ab‖² overflows beyond 10¹⁵⁴ px and underflows below 10⁻¹⁶² px: the line along x through a far
  // corner, and the diagonal through two corners 10⁻¹⁷⁰ px apart (once rejected as a = b).
  CHECK(signed_point_line_distance_px(Vec2(0, 0), Vec2(1e308, 0), Vec2(5, 3)) == 3.0);
  CHECK(signed_point_line_distance_px(Vec2(0, 0), Vec2(-1e308, 0), Vec2(5, 3)) == -3.0);
  CHECK(point_line_distance_px(Vec2(0, 0), Vec2(1e-170, 1e-170), Vec2(0, 1)) == Approx(std::sqrt(0.5)).epsilon(1e-15));
  CHECK(point_line_distance_px(Vec2(2, 0), Vec2(2, 1e300), Vec2(1e300, 7)) == Approx(1e300 - 2).epsilon(1e-15));
  CHECK(fovx::test::rejected_argument([] { point_line_distance_px(Vec2(1, 2), Vec2(1, 2), Vec2(0, 0)); }) == "b");
  CHECK(fovx::test::rejected_argument([] { point_line_distance_px(Vec2(-1e308, 0), Vec2(1e308, 0), Vec2(0, 0)); }) == "b - a");
}
