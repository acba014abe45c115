// spec: ALG-plane-merging
// Segments without a plane of their own join the significant segment whose plane they fit (§4.4.3).
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "fovx/fusion/plane_merging.hpp"
#include "support/geometry_generators.hpp"

using namespace fovx;

namespace {

// A scan line on the wall z = depth at height y, columns x from x0 on.
std::vector<Vec3> scan_line(double x0, double y, double depth, int n = 10) {
  std::vector<Vec3> points;
  for (int i = 0; i < n; ++i) points.push_back(Vec3(x0 + 0.1 * i, y, depth));
  return points;
}

std::vector<Vec3> joined(std::vector<Vec3> a, const std::vector<Vec3>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

MergeParameters laser_like() { return MergeParameters{PlaneParameters{}, 0.03, 0.03 * 0.03}; }

}  // namespace

TEST_CASE("a one-scan segment on the wall joins it, one off the wall is removed, by hand",
          "[ALG-plane-merging][ERR-4.8][ERR-4.17][analytic]") {
  const std::vector<std::vector<Vec3>> segments{
      joined(scan_line(0, 0, 10), scan_line(0, 0.5, 10)),  // two scans: significant
      scan_line(1.0, 0.2, 10),                             // one scan on the same wall
      scan_line(1.0, 0.2, 11),                             // one scan a metre behind it
      {},                                                  // no point
  };
  const MergeResult r = merged_planes(segments, laser_like());
  REQUIRE(r.planes.size() == 1);
  CHECK(r.plane_of_segment == std::vector<int>{0, 0, -1, -1});
  CHECK(r.planes[0].segments == std::vector<int>{0, 1});
  CHECK(r.planes[0].points_c.size() == 30);
  CHECK(r.merged == 1);
  CHECK(r.ambiguous == 2);
  CHECK(r.collinear == 2);
  CHECK(r.too_few_points == 1);
  // ΔVar of the segment a metre behind is far above τ = σ_l² = 9·10⁻⁴ m²: ten of thirty points 1 m off
  // any plane the other twenty allow leave a mean squared distance of some 10⁻² m² whatever the tilt.
  CHECK(variance_change_m2(segments[0], segments[2]) > 10 * 0.03 * 0.03);
  CHECK(variance_change_m2(segments[0], segments[1]) == Approx(0.0).margin(1e-12));
}

TEST_CASE("every merge changed the variance by at most τ, and the counts add up", "[ALG-plane-merging][property]") {
  rc::prop("random segments on two walls", [] {
    std::vector<std::vector<Vec3>> segments;
    for (int k = *rc::gen::inRange(0, 8); k > 0; --k) {
      const double depth = *rc::gen::element(10.0, 12.0);
      const double x0 = *test::uniform(-3, 3);
      std::vector<Vec3> points = scan_line(x0, *test::uniform(-1, 1), depth, *rc::gen::inRange(0, 12));
      if (*rc::gen::inRange(0, 2) == 0) points = joined(points, scan_line(x0, *test::uniform(-1, 1), depth, 6));
      segments.push_back(points);
    }
    const MergeParameters parameters = laser_like();
    const MergeResult r = merged_planes(segments, parameters);
    RC_ASSERT(static_cast<int>(r.planes.size()) + r.merged + r.ambiguous == static_cast<int>(segments.size()));
    RC_CLASSIFY(r.merged > 0, "some segment merged");
    RC_CLASSIFY(r.ambiguous > 0, "some segment ambiguous");
    for (const MergedPlane& plane : r.planes) {
      std::vector<Vec3> grown = segments[static_cast<std::size_t>(plane.segments.front())];
      for (std::size_t k = 1; k < plane.segments.size(); ++k) {
        const auto& added = segments[static_cast<std::size_t>(plane.segments[k])];
        RC_ASSERT(variance_change_m2(grown, added) <= parameters.threshold_m2 + 1e-15);
        grown = joined(grown, added);
      }
      RC_ASSERT(grown.size() == plane.points_c.size());
    }
  });
}
