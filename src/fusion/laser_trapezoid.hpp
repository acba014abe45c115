#pragma once
// spec: ALG-laser-trapezoid (spec/4.5-competitive-fusion.md) — §4.5.1, p. 145: the smallest trapezoid with
// bases along the search axis that holds a segment's projected laser points, the region EQ-4.11 calls
// covered by the laser.

#include <optional>
#include <vector>

#include "fovx/fusion/line_subsets.hpp"

namespace fovx {

/// Bases at u_min and u_max (search coordinates), legs bounding the points from smaller v (upper) and
/// from larger v (lower).
struct LaserTrapezoid {
  double u_min = 0.0;
  double u_max = 0.0;
  Line2 upper;
  Line2 lower;
};

/// The trapezoid of least area around the points: its area (u_max − u_min)·(lower − upper at u_mid) splits
/// into two independent choices, each leg the edge of the points' convex hull that spans u_mid (at a hull
/// vertex there, the edge to its left); horizontal legs through the extreme points when all points share
/// one u. nullopt without points; a non-finite point is an InvalidArgument naming it (points_px[i]).
/// spec: ALG-laser-trapezoid
std::optional<LaserTrapezoid> minimal_laser_trapezoid(const std::vector<Vec2>& points_px);

}  // namespace fovx
