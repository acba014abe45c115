#pragma once
// spec: ALG-validation-trees (spec/4.6-validation.md) — §4.6.2: the signals the maps are tested against.
// OT_T is the laser-only map itself; this file makes the cells of the rest of them: the plane's cells by
// which OT_S extends OT_T, and the true surface points a camera saw for OT_G. What is read of the
// simulator's truth in a dataset is pipeline/truth_points.hpp's.

#include <opencv2/core.hpp>
#include <vector>

#include "fovx/fusion/segment_planes.hpp"
#include "fovx/sensors/camera.hpp"
#include "fovx/validation/occupied_cells.hpp"

namespace fovx {

/// An inclusive box of cell columns (north and east keys), all heights.
struct CellColumns {
  int min_north = 0, max_north = -1, min_east = 0, max_east = -1;
  bool empty() const { return max_north < min_north || max_east < min_east; }
};

/// The columns of the cells a tree knows (free or occupied); empty for an empty tree.
CellColumns known_columns(const octomap::OcTree& tree);

/// The smallest box holding both.
CellColumns columns_union(const CellColumns& a, const CellColumns& b);

/// Every cell of the columns that the plane cuts (ALG-cell-plane-cut). The plane must be a ground: its
/// normal within 60° of the vertical (an InvalidArgument naming plane otherwise).
/// spec: ALG-validation-trees
OccupiedCells ground_plane_cells(const Plane& plane, const CellColumns& region, double resolution_m);

/// The true surface points one exposure saw: the pixels on a grid of step_px (from the image's corner)
/// with a true range in (0, max_range_m], at that range along their rays (grid of the image's camera)
/// and moved to o. true_range_m is CV_32F (NaN: nothing), of the grid's image size.
struct TrueViewSampling {
  int step_px = 2;
  double max_range_m = 30.0;
};
std::vector<Vec3> camera_true_points_o(const PixelGrid& grid, const cv::Mat& true_range_m, const Mat4& T_o_from_c,
                                       const TrueViewSampling& sampling);

}  // namespace fovx
