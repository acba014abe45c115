#include "fovx/validation/validation_trees.hpp"

#include <algorithm>
#include <cmath>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/geometry/unit_vector.hpp"
#include "fovx/map/leaf_comparison.hpp"
#include "fovx/map/octree_integration.hpp"
#include "fovx/validation/cell_plane_cut.hpp"

namespace fovx {

CellColumns known_columns(const octomap::OcTree& tree) {
  CellColumns box;
  bool first = true;
  for_each_known_region(tree, tree, [&](const CellRegion& r) {
    const int half = r.depth < 16 ? 1 << (15 - r.depth) : 0;
    const int lo_n = r.key[0] - half, hi_n = r.depth < 16 ? r.key[0] + half - 1 : r.key[0];
    const int lo_e = r.key[1] - half, hi_e = r.depth < 16 ? r.key[1] + half - 1 : r.key[1];
    if (first) {
      box = CellColumns{lo_n, hi_n, lo_e, hi_e};
      first = false;
      return;
    }
    box = columns_union(box, CellColumns{lo_n, hi_n, lo_e, hi_e});
  });
  return box;
}

CellColumns columns_union(const CellColumns& a, const CellColumns& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return CellColumns{std::min(a.min_north, b.min_north), std::max(a.max_north, b.max_north), std::min(a.min_east, b.min_east),
                     std::max(a.max_east, b.max_east)};
}

OccupiedCells ground_plane_cells(const Plane& plane, const CellColumns& region, double resolution_m) {
  require_finite(plane.centroid, "plane.centroid");
  require_finite(plane.normal, "plane.normal");
  if (plane.normal.isZero(0.0)) throw InvalidArgument("plane.normal", "must not be the zero vector");
  const Vec3 n = unit_vector(plane.normal);
  if (std::abs(n.z()) < 0.5) throw InvalidArgument("plane.normal", "is no ground's: it is more than 60° from the vertical");
  const octomap::OcTree tree(resolution_m);
  const double d = resolution_m;
  // Over a column of width d the plane's height varies by ±(d/2)(|n_x| + |n_y|)/|n_z| about its centre.
  const double spread_m = 0.5 * d * (std::abs(n.x()) + std::abs(n.y())) / std::abs(n.z()) + d;
  OccupiedCells cells{resolution_m, {}};
  for (int kn = region.min_north; kn <= region.max_north; ++kn) {
    for (int ke = region.min_east; ke <= region.max_east; ++ke) {
      const double x = tree.keyToCoord(static_cast<octomap::key_type>(kn));
      const double y = tree.keyToCoord(static_cast<octomap::key_type>(ke));
      const double z = plane.centroid.z() - (n.x() * (x - plane.centroid.x()) + n.y() * (y - plane.centroid.y())) / n.z();
      if (!inside_octree_cube(z - spread_m, d) || !inside_octree_cube(z + spread_m, d)) continue;  // no cell of the tree
      const int k_lo = tree.coordToKey(z - spread_m), k_hi = tree.coordToKey(z + spread_m);
      for (int kd = k_lo; kd <= k_hi; ++kd) {
        const Vec3 centre(x, y, tree.keyToCoord(static_cast<octomap::key_type>(kd)));
        if (!plane_cuts_cell(centre, d, plane.centroid, n)) continue;
        cells.keys.push_back(packed_key(octomap::OcTreeKey(static_cast<octomap::key_type>(kn), static_cast<octomap::key_type>(ke),
                                                           static_cast<octomap::key_type>(kd))));
      }
    }
  }
  std::sort(cells.keys.begin(), cells.keys.end());
  return cells;
}

std::vector<Vec3> camera_true_points_o(const PixelGrid& grid, const cv::Mat& true_range_m, const Mat4& T_o_from_c,
                                       const TrueViewSampling& sampling) {
  if (sampling.step_px < 1) throw InvalidArgument("sampling.step_px", "must be at least 1");
  if (true_range_m.type() != CV_32FC1 || static_cast<std::size_t>(true_range_m.total()) != grid.ray_c.size()) {
    throw InvalidArgument("true_range_m", "must be CV_32F of the camera's image size");
  }
  std::vector<Vec3> points;
  for (int v = 0; v < true_range_m.rows; v += sampling.step_px) {
    for (int u = 0; u < true_range_m.cols; u += sampling.step_px) {
      const double r = true_range_m.at<float>(v, u);
      if (!(r > 0.0) || r > sampling.max_range_m) continue;
      const Vec3& ray_c =
          grid.ray_c[static_cast<std::size_t>(v) * static_cast<std::size_t>(true_range_m.cols) + static_cast<std::size_t>(u)];
      points.push_back(transform_point(T_o_from_c, r * ray_c));
    }
  }
  return points;
}

}  // namespace fovx
