// spec: ALG-cell-plane-cut
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>

#include <algorithm>

#include "support/geometry_generators.hpp"
#include "validation/cell_plane_cut.hpp"

using namespace fovx;

TEST_CASE("a plane cuts or touches a cube exactly within its half-extent along the normal, by hand", "[ALG-cell-plane-cut][analytic]") {
  const Vec3 centre(0, 0, 0);
  CHECK(plane_cuts_cell(centre, 1.0, Vec3(0, 0, 0.5), Vec3(0, 0, 1)));   // touches the top face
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
    if (clear || straddles) RC_ASSERT(plane_cuts_cell(c, d, m, n) == straddles);
  });
}
