#pragma once
// spec: ALG-plane-conditions, EQ-4.7 (spec/4.4-cooperative-fusion.md), EQ-4.8, EQ-4.9
// (spec/4.5-competitive-fusion.md) — §4.4.3: when a segment's point set defines a plane, the plane in
// normalised form, and how well the points fit it.

#include <string>
#include <string_view>

#include "fovx/geometry/principal_components.hpp"
#include "fovx/geometry/types.hpp"

namespace fovx {

struct PlaneParameters {
  int min_points = 4;          ///< n > 3 as printed (ERR-4.6); 3 is the option
  double spread_factor = 2.0;  ///< k_spread: √(λ2/n) ≥ k_spread·σ_l, linear independence beyond the noise
};

enum class PlaneCondition {
  defined,         ///< the segment is significant
  too_few_points,  ///< n < min_points
  collinear,       ///< the spread along the second axis does not exceed the noise (one scan, ERR-4.5)
};

/// Whether a point set defines a plane: enough points, spread along two axes beyond σ_l (> 0).
/// spec: ALG-plane-conditions
PlaneCondition plane_condition(const PrincipalComponents<3>& components, double sigma_l_m, const PlaneParameters& parameters);

/// E: m + s·v̂1 + t·v̂2, with the normal v̂3 = v̂1 × v̂2 turned towards the camera's origin (v̂3·m ≤ 0) and v̂2
/// turned with it, so that (v̂1, v̂2, v̂3) stays right-handed (ERR-4.7: unit vectors, not norms).
struct Plane {
  Vec3 centroid = Vec3::Zero();
  Vec3 v1 = Vec3::UnitX();
  Vec3 v2 = Vec3::UnitY();
  Vec3 normal = Vec3::UnitZ();
};

/// Rejects a plane whose centroid is not finite or whose normal is not a unit vector (within 1e-9),
/// naming argument.centroid or argument.normal: what is computed on it would not be finite.
void require_valid_plane(const Plane& plane, std::string_view argument);

/// The plane of a point set in c from its principal components.
/// spec: EQ-4.7
Plane approximating_plane(const PrincipalComponents<3>& components);

/// Var(E'_O) = v̂3ᵀ·(S/n)·v̂3 = λ3/n, the mean squared distance of the points from their plane (ERR-4.4,
/// ERR-4.9).
/// spec: EQ-4.8
double plane_variance_m2(const PrincipalComponents<3>& components);

/// σ_E = max(σ_l, √Var(E'_O)): never below the laser's own noise (σ_l > 0, variance ≥ 0).
/// spec: EQ-4.9
double approximation_sigma_m(double variance_m2, double sigma_l_m);

namespace printed {
/// Eq. 4.8 with the scatter matrix of eq. 4.6 as printed: λ3, the sum of squared distances (ERR-4.4).
double plane_variance_eq_4_8(const PrincipalComponents<3>& components);
}  // namespace printed

}  // namespace fovx
