// spec: ALG-ground-plane
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <algorithm>

#include "fovx/validation/ground_plane.hpp"
#include "support/geometry_generators.hpp"

using namespace fovx;

TEST_CASE("quantiles by linear interpolation between order statistics, by hand", "[ALG-ground-plane][analytic]") {
  CHECK(interpolated_quantile({4, 1, 3, 2}, 0.5) == 2.5);
  CHECK(interpolated_quantile({4, 1, 3, 2}, 0.75) == 3.25);
  CHECK(interpolated_quantile({7}, 0.3) == 7.0);
  CHECK_THROWS_WITH(interpolated_quantile({}, 0.5), Catch::Contains("values"));
  CHECK_THROWS_WITH(interpolated_quantile({1, 2}, 1.5), Catch::Contains("'q'"));
}

TEST_CASE("a square of hits with one above and one below the ground: E_G and Fig. 4.35's figures by hand", "[ALG-ground-plane][analytic]") {
  // Centroid at the origin, spread 4 m² along x and y against 0.02 m² along z: E_G is z = 0.
  const std::vector<Vec3> hits{{1, 1, 0}, {1, -1, 0}, {-1, 1, 0}, {-1, -1, 0}, {0, 0, 0.1}, {0, 0, -0.1}};
  const GroundPlaneFit fit = ground_plane_fit(hits, 12);
  CHECK(std::abs(fit.plane.normal.z()) == Approx(1.0).epsilon(1e-15));
  CHECK(fit.plane.centroid.norm() < 1e-16);
  CHECK(fit.count == 6);
  CHECK(fit.share == 0.5);
  CHECK(fit.max_m == Approx(0.1).epsilon(1e-15));
  CHECK(fit.median_m == Approx(0.0).margin(1e-16));             // sorted 0, 0, 0, 0, 0.1, 0.1: position 2.5
  CHECK(fit.upper_quartile_m == Approx(0.075).epsilon(1e-14));  // position 3.75
  CHECK_THROWS_WITH(ground_plane_fit({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, 3), Catch::Contains("one line"));
  CHECK_THROWS_WITH(ground_plane_fit({{0, 0, 0}, {1, 0, 0}}, 2), Catch::Contains("ground_hits_o"));
  CHECK_THROWS_WITH(ground_plane_fit(hits, 5), Catch::Contains("total_hits"));
}

TEST_CASE("hits on a plane give that plane, and the figures order as quantiles do", "[ALG-ground-plane][property]") {
  rc::prop("random planes, hits with noise", [] {
    const Vec3 normal = (*test::vec3_in(-1, 1)).normalized(), origin = *test::vec3_in(-20, 20);
    RC_PRE(normal.allFinite());
    const Vec3 u = normal.unitOrthogonal(), v = normal.cross(u);
    const double noise = *rc::gen::element(0.0, 0.01, 0.2);
    std::vector<Vec3> hits;
    for (int k = 0; k < 40; ++k) {  // a 5 × 8 grid of 2.5 m, jittered: never one line
      const double a = 2.5 * (k % 8) - 10 + *test::uniform(-1, 1), b = 2.5 * (k / 8) - 5 + *test::uniform(-1, 1);
      hits.push_back(origin + a * u + b * v + noise * *test::uniform(-1, 1) * normal);
    }
    const GroundPlaneFit fit = ground_plane_fit(hits, 100);
    RC_ASSERT(fit.median_m <= fit.upper_quartile_m);
    RC_ASSERT(fit.upper_quartile_m <= fit.max_m);
    // PCA's plane has the least sum of squared orthogonal distances of all planes: the true one included.
    double fitted = 0.0, truth = 0.0;
    for (const Vec3& p : hits) {
      fitted += std::pow(fit.plane.normal.dot(p - fit.plane.centroid), 2);
      truth += std::pow(normal.dot(p - origin), 2);
    }
    RC_ASSERT(fitted <= truth * (1 + 1e-9) + 1e-18);
    if (noise == 0.0) RC_ASSERT(fit.max_m < 1e-9);
    RC_ASSERT(fit.share == 0.4);
  });
}
