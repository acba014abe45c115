#include "fovx/validation/ground_plane.hpp"

#include <algorithm>
#include <cmath>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/geometry/principal_components.hpp"

namespace fovx {

double interpolated_quantile(std::vector<double> values, double q) {
  if (values.empty()) throw InvalidArgument("values", "must not be empty");
  require_in_range(q, 0.0, 1.0, "q");
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (position - static_cast<double>(below)) * (values[above] - values[below]);
}

GroundPlaneFit ground_plane_fit(const std::vector<Vec3>& ground_hits_o, long long total_hits) {
  if (ground_hits_o.size() < 3) throw InvalidArgument("ground_hits_o", "needs at least three points for a plane");
  for (const Vec3& p : ground_hits_o) require_finite(p, "ground_hits_o");
  if (total_hits < static_cast<long long>(ground_hits_o.size())) throw InvalidArgument("total_hits", "must count at least the ground hits");
  const PrincipalComponents<3> pc = principal_components(ground_hits_o);
  // λ2 = 0: the points lie on one line, which no single plane holds.
  if (!(pc.eigenvalues(1) > 1e-12 * pc.eigenvalues(0))) throw InvalidArgument("ground_hits_o", "lie on one line: no plane");
  GroundPlaneFit fit;
  fit.plane = approximating_plane(pc);
  fit.count = static_cast<int>(ground_hits_o.size());
  fit.share = static_cast<double>(fit.count) / static_cast<double>(total_hits);
  std::vector<double> distances;
  distances.reserve(ground_hits_o.size());
  for (const Vec3& p : ground_hits_o) distances.push_back(std::abs(fit.plane.normal.dot(p - fit.plane.centroid)));
  fit.max_m = *std::max_element(distances.begin(), distances.end());
  fit.median_m = interpolated_quantile(distances, 0.5);
  fit.upper_quartile_m = interpolated_quantile(distances, 0.75);
  return fit;
}

}  // namespace fovx
