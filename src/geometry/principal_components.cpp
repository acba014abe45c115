#include "geometry/principal_components.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/invalid_argument.hpp"
#include "core/require.hpp"

namespace fovx {
namespace {

template <int N>
PrincipalComponents<N> components_of(const std::vector<Eigen::Matrix<double, N, 1>>& points) {
  using Result = PrincipalComponents<N>;
  if (points.empty()) throw InvalidArgument("points", "needs at least one point");
  Result r;
  r.count = static_cast<int>(points.size());
  for (const auto& p : points) {
    require_finite(p, "points");
    r.centroid += p;
  }
  r.centroid /= static_cast<double>(points.size());
  for (const auto& p : points) r.scatter += (p - r.centroid) * (p - r.centroid).transpose();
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

PrincipalComponents<2> principal_components(const std::vector<Eigen::Vector2d>& points) { return components_of<2>(points); }
PrincipalComponents<3> principal_components(const std::vector<Eigen::Vector3d>& points) { return components_of<3>(points); }

}  // namespace fovx
