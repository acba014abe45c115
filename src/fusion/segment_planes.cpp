#include "fovx/fusion/segment_planes.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {

PlaneCondition plane_condition(const PrincipalComponents<3>& components, double sigma_l_m, const PlaneParameters& parameters) {
  require_positive(sigma_l_m, "sigma_l_m");
  if (parameters.min_points < 3) throw InvalidArgument("parameters.min_points", "must be at least 3");
  require_positive(parameters.spread_factor, "parameters.spread_factor");
  if (components.count < parameters.min_points) return PlaneCondition::too_few_points;
  if (components.spread(1) < parameters.spread_factor * sigma_l_m) return PlaneCondition::collinear;
  return PlaneCondition::defined;
}

void require_valid_plane(const Plane& plane, std::string_view argument) {
  require_finite(plane.centroid, argument, ".centroid");
  require_finite(plane.normal, argument, ".normal");
  if (std::abs(plane.normal.norm() - 1.0) > 1e-9) {
    throw InvalidArgument(std::string(argument) + ".normal", "must be a unit vector");
  }
}

Plane approximating_plane(const PrincipalComponents<3>& components) {
  Plane plane{components.centroid, components.eigenvectors.col(0), components.eigenvectors.col(1), Vec3::Zero()};
  plane.normal = plane.v1.cross(plane.v2).normalized();
  if (plane.normal.dot(plane.centroid) > 0.0) {
    plane.normal = -plane.normal;
    plane.v2 = -plane.v2;
  }
  return plane;
}

double plane_variance_m2(const PrincipalComponents<3>& components) {
  if (components.count < 1) throw InvalidArgument("components", "hold no point");
  return components.eigenvalues(2) / components.count;
}

double approximation_sigma_m(double variance_m2, double sigma_l_m) {
  require_positive(sigma_l_m, "sigma_l_m");
  require_finite(variance_m2, "variance_m2");
  require_non_negative(variance_m2, "variance_m2");
  return std::max(sigma_l_m, std::sqrt(variance_m2));
}

namespace printed {
double plane_variance_eq_4_8(const PrincipalComponents<3>& components) { return components.eigenvalues(2); }
}  // namespace printed

}  // namespace fovx
