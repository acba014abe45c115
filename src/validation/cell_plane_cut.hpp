#pragma once
// spec: ALG-cell-plane-cut (spec/4.6-validation.md) — §4.6.2: which cells the ground plane E_G cuts, the
// cells by which OT_S extends OT_T.

#include "fovx/geometry/types.hpp"

namespace fovx {

/// Whether the plane through plane_point_m with normal plane_normal (any length but zero) cuts or touches
/// the cube of edge edge_m centred on centre_m: |n̂·(c − m)| ≤ (d/2)·(|n̂_x| + |n̂_y| + |n̂_z|), decided
/// exactly on the given doubles (geometry/exact_dot_sign.hpp), for normals of any length. A non-finite
/// input, an edge ≤ 0 or a zero normal is an InvalidArgument naming it.
/// spec: ALG-cell-plane-cut
bool plane_cuts_cell(const Vec3& centre_m, double edge_m, const Vec3& plane_point_m, const Vec3& plane_normal);

}  // namespace fovx
