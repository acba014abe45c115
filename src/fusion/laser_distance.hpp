#pragma once
// spec: ALG-laser-distance (spec/4.5-competitive-fusion.md) — §4.5.1, p. 145, Fig. 4.18: how far an
// approximated point lies from the region its segment's laser points cover, measured on the segment's
// plane, the lengths |kl| and |kp̃| that EQ-4.11 turns into η_d.

#include <optional>

#include "fovx/fusion/laser_trapezoid.hpp"
#include "fovx/fusion/polygon_backprojection.hpp"
#include "fovx/fusion/trapezoids.hpp"

namespace fovx {

/// Where the snapshot was made: the full-resolution camera, the search axis of its segmentation and the
/// polygon parameters (θ_graze, Z_max,F) with which k and l are put on the plane.
struct SnapshotView {
  Camera camera;
  SearchAxis axis = SearchAxis::columns;
  PolygonParameters polygon;
};

struct LaserDistance {
  double kl_m = 0.0;  ///< |kl|: the laser trapezoid's width on the plane at p̃'s column
  double kp_m = 0.0;  ///< |kp̃|: from the leg point farther from p̃ to p̃
  Vec3 k_c = Vec3::Zero();
  Vec3 l_c = Vec3::Zero();
};

/// p̃_c (a point of plane_c in c) projected into the edge image (pyramid level 1) gives q; the line
/// through q parallel to the trapezoid's bases (the search axis's columns) meets its legs in k' and l' —
/// for q beside the trapezoid, where that line meets no leg, the nearest base does (ERR-4.18); both go
/// onto the plane along their camera rays (backprojected_corner) as k and l, named so that k is the one
/// farther from p̃. nullopt when p̃ is behind the camera, or k' or l' meets the plane
/// behind the camera or grazing (far meetings still count: they only say the leg is far). The trapezoid
/// is in search coordinates of the edge image.
/// spec: ALG-laser-distance
std::optional<LaserDistance> laser_distance_on_plane(const LaserTrapezoid& trapezoid, const Plane& plane_c, const Vec3& p_c,
                                                     const SnapshotView& view);

}  // namespace fovx
