// spec: ALG-cell-plane-cut
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "fovx/validation/cell_plane_cut.hpp"
#include "support/geometry_generators.hpp"

using namespace fovx;

TEST_CASE("a plane cuts or touches a cube exactly within its half-extent along the normal, by hand", "[ALG-cell-plane-cut][analytic]") {
  const Vec3 centre(0, 0, 0);
  CHECK(plane_cuts_cell(centre, 1.0, Vec3(0, 0, 0.5), Vec3(0, 0, 1)));  // touches the top face
  CHECK_FALSE(plane_cuts_cell(centre, 1.0, Vec3(0, 0, 0.5000001), Vec3(0, 0, 2)));
  // x + y + z = 1.5 touches the corner (½, ½, ½); the normal's length does not matter.
  CHECK(plane_cuts_cell(centre, 1.0, Vec3(0.5, 0.5, 0.5), Vec3(3, 3, 3)));
  CHECK_FALSE(plane_cuts_cell(centre, 1.0, Vec3(0.5, 0.5, 0.5000001), Vec3(1, 1, 1)));
  CHECK(plane_cuts_cell(Vec3(10.25, 3.75, -0.25), 0.5, Vec3(0, 0, 0), Vec3(0, 0, 1)));  // a ground cell of a 0.5 m map
  CHECK_FALSE(plane_cuts_cell(Vec3(10.25, 3.75, -0.75), 0.5, Vec3(0, 0, 0), Vec3(0, 0, 1)));
  CHECK_THROWS_WITH(plane_cuts_cell(centre, 0.0, centre, Vec3(0, 0, 1)), Catch::Contains("edge_m"));
  CHECK_THROWS_WITH(plane_cuts_cell(centre, 1.0, centre, Vec3(0, 0, 0)), Catch::Contains("plane_normal"));
  CHECK_THROWS_WITH(plane_cuts_cell(Vec3(NAN, 0, 0), 1.0, centre, Vec3(0, 0, 1)), Catch::Contains("centre_m"));
}

TEST_CASE("a plane cuts a cube exactly when its corners are not all strictly on one side", "[ALG-cell-plane-cut][property]") {
  rc::prop("random cubes and planes, against the eight corners", [] {
    const Vec3 c = *test::vec3_in(-5, 5), m = *test::vec3_in(-5, 5), n = *test::vec3_in(-1, 1);
    const double d = *test::uniform(0.05, 3);
    RC_PRE(n.norm() > 1e-3);
    double lo = INFINITY, hi = -INFINITY;
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner = c + 0.5 * d * Vec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
      const double side = n.normalized().dot(corner - m);
      lo = std::min(lo, side);
      hi = std::max(hi, side);
    }
    const bool straddles = lo <= 0.0 && hi >= 0.0;
    const bool clear = std::min(std::abs(lo), std::abs(hi)) > 1e-9;  // away from touching, where rounding decides
    RC_CLASSIFY(straddles, "cut");
    RC_CLASSIFY(!clear, "within 1e-9 of touching");
    if (clear || straddles) RC_ASSERT(plane_cuts_cell(c, d, m, n) == straddles);
  });
}

TEST_CASE("a plane through a corner of the cube touches it, one ulp outside it does not, for normals of any length",
          "[ALG-cell-plane-cut][property]") {
  rc::prop("dyadic cubes (their corners exact), any normal, scaled by 2^-1000 to 2^1000", [] {
    // Centre on a 1/64 grid, edge a power of two: c + (d/2)·s is exact, so the touch is exact.
    const Vec3 c = Vec3(*rc::gen::inRange(-640, 640), *rc::gen::inRange(-640, 640), *rc::gen::inRange(-640, 640)) / 64.0;
    const double d = std::ldexp(1.0, *rc::gen::inRange(-4, 4));
    const Vec3 n = *test::vec3_in(-1, 1);
    RC_PRE(n.x() != 0.0 && n.y() != 0.0 && n.z() != 0.0);
    const Vec3 s(n.x() > 0 ? 1 : -1, n.y() > 0 ? 1 : -1, n.z() > 0 ? 1 : -1);
    const Vec3 corner = c + 0.5 * d * s;  // the corner farthest along n: the plane n·x = n·corner touches it
    const int k = *rc::gen::inRange(0, 3);
    Vec3 outside = corner, inside = corner;
    outside[k] = std::nextafter(corner[k], s[k] * INFINITY);
    inside[k] = std::nextafter(corner[k], -s[k] * INFINITY);
    const Vec3 scaled = n * std::ldexp(1.0, *rc::gen::inRange(-1000, 1000));
    RC_ASSERT(plane_cuts_cell(c, d, corner, scaled));
    RC_ASSERT(!plane_cuts_cell(c, d, outside, scaled));
    RC_ASSERT(plane_cuts_cell(c, d, inside, scaled));
  });
}

TEST_CASE("normals of 1e200 and 1e-200 decide as the unit normal does, by hand", "[ALG-cell-plane-cut][analytic]") {
  const Vec3 centre(0, 0, 0);
  for (const double length : {1e200, 1e-200, 1e-310, 1.7e308}) {
    INFO(length);
    CHECK(plane_cuts_cell(centre, 1.0, Vec3(0, 0, 0.5), Vec3(0, 0, length)));  // touches the top face
    CHECK_FALSE(plane_cuts_cell(centre, 1.0, Vec3(0, 0, 0.75), Vec3(0, 0, length)));
    CHECK(plane_cuts_cell(centre, 1.0, Vec3(0.5, 0.5, 0.5), Vec3(length, length, length)));  // touches a corner
    CHECK_FALSE(plane_cuts_cell(centre, 1.0, Vec3(0.5, 0.5, std::nextafter(0.5, 1.0)), Vec3(length, length, length)));
  }
  // Lengths near the largest double: the cell 1e300 m out, touched on its face, and missed by a plane
  // half a cell beyond it.
  CHECK(plane_cuts_cell(Vec3(1e300, 0, 0), 2e299, Vec3(1.1e300, 5, 5), Vec3(1, 0, 0)));
  CHECK_FALSE(plane_cuts_cell(Vec3(1e300, 0, 0), 2e299, Vec3(1.2e300, 5, 5), Vec3(1, 0, 0)));
}
