#pragma once
// spec: ALG-principal-components (spec/3.1-calibration.md) — the principal component analysis that the
// calibration's regression line (§3.1.4) and the cooperative fusion's lines and planes (§4.4, eqs.
// 4.4–4.6, EQ-4.8) share: centroid, scatter matrix and its ordered eigen-decomposition.

#include <Eigen/Core>
#include <vector>

namespace fovx {

template <int N>
struct PrincipalComponents {
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;

  int count = 0;                             ///< n, the number of points
  Vector centroid = Vector::Zero();          ///< m = (1/n)·Σ p (EQ-4.4)
  Matrix scatter = Matrix::Zero();           ///< S = Σ (p − m)(p − m)ᵀ, no 1/n (EQ-4.5, EQ-4.6 as printed)
  Vector eigenvalues = Vector::Zero();       ///< of S, λ1 ≥ λ2 ≥ … ≥ 0 (rounding below 0 is cut to 0)
  Matrix eigenvectors = Matrix::Identity();  ///< unit columns, column i belongs to eigenvalues(i)
  /// λ_N/λ1 ∈ [0, 1]: 1 for an isotropic cloud, 0 when the points span fewer than N dimensions (0 for
  /// identical points, where every λ is 0).
  double condition_ratio = 0.0;

  /// √(λ_i/n): the standard deviation of the points along axis i (the root-mean-square distance of the
  /// points from the subspace spanned by the other axes, for i = N − 1).
  double spread(int i) const;
};

/// The components of at least one finite point (InvalidArgument naming points otherwise).
/// spec: ALG-principal-components
PrincipalComponents<2> principal_components(const std::vector<Eigen::Vector2d>& points);
/// For a segment's point set this is §4.4.3's centroid m, centred points V and scatter V·Vᵀ.
/// spec: ALG-principal-components, EQ-4.4, EQ-4.5, EQ-4.6
PrincipalComponents<3> principal_components(const std::vector<Eigen::Vector3d>& points);
/// The components of a's points followed by b's, bit for bit those of the joined list, without joining
/// it: the plane merging of §4.4.3 tries every segment against every plane.
/// spec: ALG-principal-components
PrincipalComponents<3> principal_components_of_union(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b);

}  // namespace fovx
