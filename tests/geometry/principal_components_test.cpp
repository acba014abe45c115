// spec: ALG-principal-components, ERR-4.5
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "fovx/geometry/principal_components.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"
#include "support/tolerances.hpp"

using namespace fovx;
using fovx::test::max_abs_difference;

TEST_CASE("principal components of a cross in the x-y plane, by hand", "[ALG-principal-components][analytic]") {
  // (±1, 0, 0) and (0, ±2, 0) about (10, 20, 30): S = diag(2, 8, 0).
  const Vec3 c(10, 20, 30);
  const auto pca = principal_components(std::vector<Vec3>{c + Vec3(1, 0, 0), c + Vec3(-1, 0, 0), c + Vec3(0, 2, 0), c + Vec3(0, -2, 0)});
  CHECK(pca.count == 4);
  CHECK(max_abs_difference(pca.centroid, c) == 0.0);
  CHECK(max_abs_difference(pca.scatter, Vec3(2, 8, 0).asDiagonal().toDenseMatrix()) == 0.0);
  CHECK(max_abs_difference(pca.eigenvalues, Vec3(8, 2, 0)) < 1e-14);
  CHECK(std::abs(pca.eigenvectors.col(0).dot(Vec3::UnitY())) == fovx::test::near_exact(1.0));
  CHECK(std::abs(pca.eigenvectors.col(1).dot(Vec3::UnitX())) == fovx::test::near_exact(1.0));
  CHECK(std::abs(pca.eigenvectors.col(2).dot(Vec3::UnitZ())) == fovx::test::near_exact(1.0));
  CHECK(pca.spread(0) == fovx::test::near_exact(std::sqrt(2.0)));  // √(8/4)
  CHECK(pca.condition_ratio == 0.0);
  // In 2-D: (0, 0), (4, 0), (0, 2), (4, 2): S = diag(16, 4), λ2/λ1 = 1/4.
  const auto flat = principal_components(std::vector<Eigen::Vector2d>{{0, 0}, {4, 0}, {0, 2}, {4, 2}});
  CHECK(max_abs_difference(flat.centroid, Eigen::Vector2d(2, 1)) == 0.0);
  CHECK(max_abs_difference(flat.eigenvalues, Eigen::Vector2d(16, 4)) < 1e-13);
  CHECK(flat.condition_ratio == fovx::test::near_exact(0.25));
  CHECK(fovx::test::rejected_argument([] { principal_components(std::vector<Vec3>{}); }) == "points");
  CHECK(fovx::test::rejected_argument([] { principal_components(std::vector<Vec3>{Vec3(0, NAN, 0)}); }) == "points");
}

TEST_CASE("collinear and coplanar points give a singular scatter matrix", "[ERR-4.5][analytic]") {
  // One scan across a plane is a line: rank one, not "positiv definit".
  std::vector<Vec3> line, plane;
  for (int k = 0; k < 6; ++k) {
    line.push_back(Vec3(1, 2, -1) * k + Vec3(5, 5, 5));
    plane.push_back(Vec3(k % 3, k / 3, 0.5 * (k % 3) - 2.0 * (k / 3)));
  }
  const auto l = principal_components(line), p = principal_components(plane);
  CHECK(l.eigenvalues(0) == fovx::test::near_exact(6.0 * 17.5));  // Σ (k − 2.5)² · |(1, 2, −1)|² = 17.5 · 6
  CHECK(l.eigenvalues(1) < 1e-12);
  CHECK(l.eigenvalues(2) < 1e-12);
  CHECK(p.eigenvalues(1) > 0.1);
  CHECK(p.eigenvalues(2) < 1e-12);
  CHECK(p.condition_ratio < 1e-12);
  // Semidefinite: no eigenvalue below zero, even where rounding would put one there.
  CHECK(l.eigenvalues.minCoeff() >= 0.0);
}

TEST_CASE("the decomposition reconstructs the scatter and moves with the points", "[ALG-principal-components][property]") {
  rc::prop("random clouds under rigid motions", [] {
    const int n = *rc::gen::inRange(1, 40);
    std::vector<Vec3> points, moved;
    const Mat4 T = *fovx::test::any_rigid_transform();
    for (int i = 0; i < n; ++i) {
      points.push_back(*fovx::test::vec3_in(-20, 20));
      moved.push_back(transform_point(T, points.back()));
    }
    const auto pca = principal_components(points), after = principal_components(moved);
    const Mat3& V = pca.eigenvectors;
    RC_ASSERT(max_abs_difference(V.transpose() * V, Mat3::Identity()) < 1e-12);
    const double scale = 1.0 + pca.eigenvalues(0);
    RC_ASSERT(max_abs_difference(V * pca.eigenvalues.asDiagonal() * V.transpose(), pca.scatter) < 1e-12 * scale);
    RC_ASSERT(pca.eigenvalues(0) >= pca.eigenvalues(1));
    RC_ASSERT(pca.eigenvalues(1) >= pca.eigenvalues(2));
    RC_ASSERT(pca.eigenvalues(2) >= 0.0);
    RC_ASSERT(pca.condition_ratio >= 0.0 && pca.condition_ratio <= 1.0);
    // A rigid motion moves the centroid and keeps the spectrum.
    RC_ASSERT(max_abs_difference(after.centroid, transform_point(T, pca.centroid)) < 1e-9);
    RC_ASSERT(max_abs_difference(after.eigenvalues, pca.eigenvalues) < 1e-9 * scale);
    // The smallest eigenvalue is the least sum of squared distances to a plane through the centroid.
    const Vec3 other = (*fovx::test::vec3_in(-1, 1) + Vec3(0, 0, 1e-3)).normalized();
    double along_other = 0.0;
    for (const Vec3& p : points) along_other += std::pow(other.dot(p - pca.centroid), 2);
    RC_ASSERT(pca.eigenvalues(2) <= along_other + 1e-9 * scale);
  });
}

TEST_CASE("the components of a union of two lists are bit for bit those of the joined list", "[ALG-principal-components][property]") {
  rc::prop("random lists, either of them possibly empty", [] {
    const auto a = *rc::gen::container<std::vector<Vec3>>(fovx::test::vec3_in(-100, 100));
    const auto b = *rc::gen::container<std::vector<Vec3>>(fovx::test::vec3_in(-100, 100));
    RC_PRE(!a.empty() || !b.empty());
    std::vector<Vec3> joined = a;
    joined.insert(joined.end(), b.begin(), b.end());
    const PrincipalComponents<3> of_union = principal_components_of_union(a, b), of_joined = principal_components(joined);
    RC_ASSERT(of_union.count == of_joined.count);
    RC_ASSERT(of_union.centroid == of_joined.centroid);
    RC_ASSERT(of_union.scatter == of_joined.scatter);
    RC_ASSERT(of_union.eigenvalues == of_joined.eigenvalues);
    RC_ASSERT(of_union.eigenvectors == of_joined.eigenvectors);
    RC_ASSERT(of_union.condition_ratio == of_joined.condition_ratio);
  });
  CHECK(fovx::test::rejected_argument([] { principal_components_of_union({}, {}); }) == "points");
  CHECK(fovx::test::rejected_argument([] { principal_components_of_union({Vec3::Zero()}, {Vec3(0, std::nan(""), 0)}); }) == "points");
}

TEST_CASE("the scatter matrix is to the bit the sum of the outer products (p - m)(p - m)^T, in the points' order",
          "[ALG-principal-components][EQ-4.6][property]") {
  rc::prop("random clouds, in 2 and 3 dimensions", [] {
    const auto points = *rc::gen::nonEmpty(rc::gen::container<std::vector<Vec3>>(fovx::test::vec3_in(-100, 100)));
    const PrincipalComponents<3> pca = principal_components(points);
    Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
    for (const Vec3& p : points) sum += (p - pca.centroid) * (p - pca.centroid).transpose();
    RC_ASSERT(pca.scatter == sum);
    std::vector<Eigen::Vector2d> flat;
    for (const Vec3& p : points) flat.push_back(p.head<2>());
    const PrincipalComponents<2> pca2 = principal_components(flat);
    Eigen::Matrix2d sum2 = Eigen::Matrix2d::Zero();
    for (const Eigen::Vector2d& p : flat) sum2 += (p - pca2.centroid) * (p - pca2.centroid).transpose();
    RC_ASSERT(pca2.scatter == sum2);
  });
}
