#pragma once
// spec: ALG-segment-points (spec/4.4-cooperative-fusion.md) — §4.4.3: the buffered laser points whose
// projections fall inside a segment's trapezoid make that segment's point set.

#include <vector>

#include "fovx/fusion/trapezoids.hpp"

namespace fovx {

/// Whether q (search coordinates: u along the search axis) lies inside the trapezoid, boundary included:
/// first_u − ½ ≤ u ≤ last_u + ½ and upper leg ≤ v ≤ lower leg.
/// spec: ALG-segment-points
bool trapezoid_contains(const Trapezoid& trapezoid, const Vec2& q_px);

/// For every trapezoid the indices of the points inside it, ascending; a point inside several (a shared
/// base) belongs to the lowest-numbered one only.
/// spec: ALG-segment-points
std::vector<std::vector<int>> points_of_segments(const std::vector<Trapezoid>& trapezoids, const std::vector<Vec2>& points_px);

}  // namespace fovx
