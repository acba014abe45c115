#pragma once
// spec: EQ-2.54, EQ-2.55, ALG-octomap-key (spec/2.5-occupancy.md) — cells of an occupancy grid.

#include <Eigen/Core>

#include "fovx/geometry/types.hpp"

namespace fovx {

using CellIndex = Eigen::Vector3i;

/// p_m = ⌊(p_i − t_mi)/d_m + 0.5⌋: the cell whose centre is nearest, centres at t_mi + k·d_m.
/// spec: EQ-2.54
CellIndex cell_index(const Vec3& p_i, const Vec3& t_mi, double d_m);

/// p_i = p_m·d_m + t_mi: the centre of cell p_m.
/// spec: EQ-2.55
Vec3 cell_centre(const CellIndex& p_m, const Vec3& t_mi, double d_m);

/// OctoMap's key of a coordinate, ⌊p·(1/res)⌋ + 2¹⁵ per axis, computed as OctoMap does (with the
/// reciprocal); it is EQ-2.54 with t_mi = (res/2)(1, 1, 1) plus the offset 2¹⁵. Coordinates whose key
/// would leave [0, 2¹⁶) are an InvalidArgument naming argument.
/// spec: ALG-octomap-key
CellIndex octomap_key(const Vec3& p, double resolution_m, const char* argument = "p");

/// octomap_key takes ⌊p/d⌋ in [−32 768, 32 767]: within 32 767 cells either way a point and the cells
/// of a ray to it stay clear of the tree's edge.
inline constexpr double kTreeHalfWidthCells = 32767.0;

/// Whether p (finite) lies within kTreeHalfWidthCells cells of resolution_m of o on every axis.
bool lies_inside_tree(const Vec3& p, double resolution_m);

}  // namespace fovx
