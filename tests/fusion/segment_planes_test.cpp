// spec: EQ-4.4, EQ-4.5, EQ-4.6, ALG-plane-conditions, EQ-4.7, EQ-4.8, EQ-4.9
// A segment's point set as a plane (§4.4.3): centroid, centred points, scatter matrix, when the set defines
// a plane, the plane in normalised form and how well the points fit it.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/random.hpp"
#include "fovx/fusion/segment_planes.hpp"
#include "support/geometry_generators.hpp"

using namespace fovx;
using fovx::test::max_abs_difference;

namespace {

// n points of the plane through centre spanned by a, b (unit, orthogonal), in a square of side 2·half,
// each moved by noise·N(0, 1) along the normal.
std::vector<Vec3> noisy_plane(const Vec3& centre, const Vec3& a, const Vec3& b, double half, double noise, int n, Rng& rng) {
  std::vector<Vec3> points;
  const Vec3 normal = a.cross(b);
  for (int i = 0; i < n; ++i) {
    const double s = half * (2.0 * rng.uniform01() - 1.0), t = half * (2.0 * rng.uniform01() - 1.0);
    points.push_back(centre + s * a + t * b + noise * rng.standard_normal() * normal);
  }
  return points;
}

}  // namespace

TEST_CASE("centroid, centred points and scatter matrix of four points, by hand", "[EQ-4.4][EQ-4.5][EQ-4.6][analytic]") {
  // (±1, 0, 5) and (0, ±2, 5): m = (0, 0, 5); V = [±1 0 0; 0 ±2 0]; S = diag(2, 8, 0), no 1/n.
  const std::vector<Vec3> points{{1, 0, 5}, {-1, 0, 5}, {0, 2, 5}, {0, -2, 5}};
  const PrincipalComponents<3> pca = principal_components(points);
  CHECK(max_abs_difference(pca.centroid, Vec3(0, 0, 5)) < 1e-15);
  CHECK(max_abs_difference(pca.scatter, Vec3(2, 8, 0).asDiagonal().toDenseMatrix()) < 1e-14);
  CHECK(max_abs_difference(pca.eigenvalues, Vec3(8, 2, 0)) < 1e-14);
}

TEST_CASE("the scatter matrix is V·Vᵀ of the centred points: symmetric, semidefinite, trace the squared spread",
          "[EQ-4.4][EQ-4.5][EQ-4.6][property]") {
  rc::prop("random clouds", [] {
    const int n = *rc::gen::inRange(1, 30);
    std::vector<Vec3> points;
    for (int i = 0; i < n; ++i) points.push_back(*test::vec3_in(-20, 20));
    const PrincipalComponents<3> pca = principal_components(points);
    Vec3 sum = Vec3::Zero();
    Mat3 VVt = Mat3::Zero();
    for (const Vec3& p : points) sum += p;
    const Vec3 m = sum / n;
    double spread = 0.0;
    for (const Vec3& p : points) {
      VVt += (p - m) * (p - m).transpose();
      spread += (p - m).squaredNorm();
    }
    RC_ASSERT(max_abs_difference(pca.centroid, m) < 1e-10);
    RC_ASSERT(max_abs_difference(pca.scatter, VVt) < 1e-8);
    RC_ASSERT(std::abs(pca.scatter.trace() - spread) < 1e-8);
    RC_ASSERT(pca.eigenvalues.minCoeff() >= 0.0);
  });
}

TEST_CASE("too few points, collinear points and a spread plane, by hand", "[ALG-plane-conditions][ERR-4.5][ERR-4.6][analytic]") {
  const double sigma_l = 0.03;
  const PlaneParameters printed;  // n > 3
  const std::vector<Vec3> three{{0, 0, 5}, {1, 0, 5}, {0, 1, 5}};
  CHECK(plane_condition(principal_components(three), sigma_l, printed) == PlaneCondition::too_few_points);
  CHECK(plane_condition(principal_components(three), sigma_l, PlaneParameters{3, 2.0}) == PlaneCondition::defined);
  // One scan on a wall: points on a line with 1 cm of noise across it — √(λ2/n) ≈ 0.01 < 2σ_l.
  std::vector<Vec3> line;
  for (int i = 0; i < 20; ++i) line.push_back(Vec3(0.1 * i, i % 2 == 0 ? 0.01 : -0.01, 5));
  CHECK(plane_condition(principal_components(line), sigma_l, printed) == PlaneCondition::collinear);
  // Two scans 0.3 m apart: √(λ2/n) = 0.15 ≥ 0.06.
  std::vector<Vec3> two = line;
  for (int i = 0; i < 20; ++i) two[static_cast<std::size_t>(i)].y() = i % 2 == 0 ? 0.15 : -0.15;
  CHECK(plane_condition(principal_components(two), sigma_l, printed) == PlaneCondition::defined);
  CHECK_THROWS_WITH(plane_condition(principal_components(two), 0.0, printed), Catch::Contains("sigma_l_m"));
  CHECK_THROWS_WITH(plane_condition(principal_components(two), sigma_l, PlaneParameters{2, 2.0}), Catch::Contains("min_points"));
}

TEST_CASE("points within σ_l of one line never define a plane", "[ALG-plane-conditions][property]") {
  // Courant–Fischer: λ2 ≤ max over x ⊥ d of xᵀSx, and for x ⊥ d only the offsets e_i from the line are
  // left, so λ2/n ≤ max |e_i|² ≤ 3σ_l² when each coordinate of e_i lies within ±σ_l: √(λ2/n) ≤ √3·σ_l,
  // below the 2σ_l of ALG-plane-conditions. (With the laser's Gaussian noise the claim holds only
  // mostly: 6 points failed it for one random seed, 2496884297732776048, so the noise here is bounded.)
  rc::prop("points of one scan line on a random surface, each coordinate off by at most σ_l", [] {
    const double sigma_l = 0.03;
    const Vec3 start = *test::vec3_in(-10, 10), direction = (*test::vec3_in(-1, 1) + Vec3(0, 0, 2)).normalized();
    Rng rng(*rc::gen::inRange<std::uint64_t>(1, 1000000));
    const auto offset = [&] { return sigma_l * (2.0 * rng.uniform01() - 1.0); };
    std::vector<Vec3> points;
    const int n = *rc::gen::inRange(4, 200);
    for (int i = 0; i < n; ++i) points.push_back(start + 0.05 * i * direction + Vec3(offset(), offset(), offset()));
    RC_ASSERT(plane_condition(principal_components(points), sigma_l, PlaneParameters{}) == PlaneCondition::collinear);
  });
}

TEST_CASE("the plane of points on z = 5 faces the camera with unit axes, by hand", "[EQ-4.7][ERR-4.7][analytic]") {
  const std::vector<Vec3> points{{2, 0, 5}, {-2, 0, 5}, {0, 1, 5}, {0, -1, 5}};
  const Plane plane = approximating_plane(principal_components(points));
  CHECK(max_abs_difference(plane.centroid, Vec3(0, 0, 5)) < 1e-15);
  CHECK(std::abs(std::abs(plane.v1.x()) - 1.0) < 1e-12);  // the wider spread, along x
  CHECK(std::abs(std::abs(plane.v2.y()) - 1.0) < 1e-12);
  CHECK(max_abs_difference(plane.normal, Vec3(0, 0, -1)) < 1e-12);  // towards the camera at the origin
  CHECK(max_abs_difference(plane.v1.cross(plane.v2), plane.normal) < 1e-12);
}

TEST_CASE("the plane's axes are orthonormal and right-handed, face the camera, and move with the points", "[EQ-4.7][property]") {
  rc::prop("random planes in front of the camera, moved rigidly", [] {
    Rng rng(*rc::gen::inRange<std::uint64_t>(1, 1000000));
    const Mat3 R = *test::any_rotation();
    const Vec3 centre = *test::vec3_in(-5, 5) + Vec3(0, 0, 20);
    const std::vector<Vec3> points = noisy_plane(centre, R.col(0), R.col(1), 2.0, 0.01, 30, rng);
    const Plane p = approximating_plane(principal_components(points));
    RC_ASSERT(std::abs(p.v1.norm() - 1) < 1e-12);
    RC_ASSERT(std::abs(p.v2.norm() - 1) < 1e-12);
    RC_ASSERT(std::abs(p.v1.dot(p.v2)) < 1e-12);
    RC_ASSERT(max_abs_difference(p.v1.cross(p.v2), p.normal) < 1e-12);
    RC_ASSERT(p.normal.dot(p.centroid) <= 0.0);
    // A rigid motion of the points moves the plane with them (its normal up to the camera-facing sign).
    const Mat3 Q = *test::any_rotation();
    const Vec3 t = *test::vec3_in(-5, 5);
    std::vector<Vec3> moved;
    for (const Vec3& x : points) moved.push_back(Q * x + t);
    const Plane q = approximating_plane(principal_components(moved));
    RC_ASSERT(max_abs_difference(q.centroid, Q * p.centroid + t) < 1e-9);
    RC_ASSERT(std::abs(std::abs(q.normal.dot(Q * p.normal)) - 1.0) < 1e-9);
  });
}

TEST_CASE("points 2 cm either side of a plane have variance 4 cm², the printed form n times that",
          "[EQ-4.8][EQ-4.9][ERR-4.4][ERR-4.9][analytic]") {
  std::vector<Vec3> points;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 2; ++j) points.push_back(Vec3(i - 4.5, 3.0 * j - 1.5, 8.0 + ((i + j) % 2 == 0 ? 0.02 : -0.02)));
  }
  const PrincipalComponents<3> pca = principal_components(points);
  CHECK(plane_variance_m2(pca) == Approx(0.0004).epsilon(1e-9));
  CHECK(printed::plane_variance_eq_4_8(pca) == Approx(20 * 0.0004).epsilon(1e-9));
  CHECK(approximation_sigma_m(plane_variance_m2(pca), 0.03) == 0.03);  // σ_l is the floor
  CHECK(approximation_sigma_m(plane_variance_m2(pca), 0.01) == Approx(0.02).epsilon(1e-9));
  CHECK_THROWS_WITH(approximation_sigma_m(-1e-3, 0.03), Catch::Contains("variance_m2"));
  CHECK_THROWS_WITH(approximation_sigma_m(NAN, 0.03), Catch::Contains("variance_m2"));
}

TEST_CASE("the fitted plane's variance is at most the true plane's, σ_E never below σ_l, and more noise gives more σ_E",
          "[EQ-4.8][EQ-4.9][property]") {
  rc::prop("noisy random planes", [] {
    Rng rng(*rc::gen::inRange<std::uint64_t>(1, 1000000));
    const Mat3 R = *test::any_rotation();
    const Vec3 centre = *test::vec3_in(-5, 5) + Vec3(0, 0, 15);
    const double noise = *test::uniform(0.001, 0.2);
    const std::vector<Vec3> points = noisy_plane(centre, R.col(0), R.col(1), 1.0, noise, 40, rng);
    double true_plane = 0.0;
    for (const Vec3& p : points) true_plane += std::pow(R.col(2).dot(p - centre), 2);
    const double variance = plane_variance_m2(principal_components(points));
    RC_ASSERT(variance <= true_plane / 40 + 1e-12);
    RC_ASSERT(approximation_sigma_m(variance, 0.03) >= 0.03);
    // On average over many draws, twice the noise gives a larger σ_E.
    double low = 0.0, high = 0.0;
    for (int k = 0; k < 50; ++k) {
      low += approximation_sigma_m(plane_variance_m2(principal_components(noisy_plane(centre, R.col(0), R.col(1), 1.0, noise, 40, rng))),
                                   1e-6);
      high += approximation_sigma_m(
          plane_variance_m2(principal_components(noisy_plane(centre, R.col(0), R.col(1), 1.0, 2 * noise, 40, rng))), 1e-6);
    }
    RC_ASSERT(high > low);
  });
}
