#include "validation/cell_plane_cut.hpp"

#include "core/invalid_argument.hpp"
#include "core/require.hpp"

namespace fovx {

bool plane_cuts_cell(const Vec3& centre_m, double edge_m, const Vec3& plane_point_m, const Vec3& plane_normal) {
  require_finite(centre_m, "centre_m");
  require_positive(edge_m, "edge_m");
  require_finite(plane_point_m, "plane_point_m");
  require_finite(plane_normal, "plane_normal");
  if (plane_normal.norm() == 0.0) throw InvalidArgument("plane_normal", "must not be zero");
  const Vec3 n = plane_normal.normalized();
  // The cube's extent along n: its corners reach (d/2)·Σ|n_i| from the centre on either side.
  return std::abs(n.dot(centre_m - plane_point_m)) <= 0.5 * edge_m * n.cwiseAbs().sum();
}

}  // namespace fovx
