#include "fovx/geometry/principal_components.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {
namespace {

// The points of every list, list after list, without joining them: the same sums in the same order.
template <int N>
using PointLists = std::initializer_list<const std::vector<Eigen::Matrix<double, N, 1>>*>;

template <int N>
PrincipalComponents<N> components_of(PointLists<N> lists) {
  using Result = PrincipalComponents<N>;
  Result r;
  for (const auto* points : lists) r.count += static_cast<int>(points->size());
  if (r.count == 0) throw InvalidArgument("points", "needs at least one point");
  for (const auto* points : lists) {
    for (const auto& p : *points) {
      if (!p.allFinite()) require_finite(p, "points");
      r.centroid += p;
    }
  }
  r.centroid /= static_cast<double>(r.count);
  // The upper triangle, then mirrored: d_i·d_j and d_j·d_i are one product, so every entry is the sum
  // of the full outer products (p − m)(p − m)ᵀ to the bit, for about half the work.
  for (const auto* points : lists) {
    for (const auto& p : *points) {
      const typename Result::Vector d = p - r.centroid;
      for (int i = 0; i < N; ++i) {
        for (int j = i; j < N; ++j) r.scatter(i, j) += d(i) * d(j);
      }
    }
  }
  for (int i = 1; i < N; ++i) {
    for (int j = 0; j < i; ++j) r.scatter(i, j) = r.scatter(j, i);
  }
  // Eigen orders ascending; the spec orders descending.
  const Eigen::SelfAdjointEigenSolver<typename Result::Matrix> eigen(r.scatter);
  for (int i = 0; i < N; ++i) {
    r.eigenvalues(i) = std::max(0.0, eigen.eigenvalues()(N - 1 - i));
    r.eigenvectors.col(i) = eigen.eigenvectors().col(N - 1 - i);
  }
  r.condition_ratio = r.eigenvalues(0) > 0.0 ? r.eigenvalues(N - 1) / r.eigenvalues(0) : 0.0;
  return r;
}

}  // namespace

template <int N>
double PrincipalComponents<N>::spread(int i) const {
  if (i < 0 || i >= N) throw InvalidArgument("i", "must name an axis, 0 … " + std::to_string(N - 1));
  return std::sqrt(eigenvalues(i) / static_cast<double>(count));
}

template struct PrincipalComponents<2>;
template struct PrincipalComponents<3>;

PrincipalComponents<2> principal_components(const std::vector<Eigen::Vector2d>& points) { return components_of<2>({&points}); }
PrincipalComponents<3> principal_components(const std::vector<Eigen::Vector3d>& points) { return components_of<3>({&points}); }
PrincipalComponents<3> principal_components_of_union(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  return components_of<3>({&a, &b});
}

}  // namespace fovx
