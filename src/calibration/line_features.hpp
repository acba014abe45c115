#pragma once
// spec: EQ-3.1, EQ-3.3, ALG-regression-line (spec/3.1-calibration.md) — the geometric features of Li et
// al.'s calibration: a point's distance from an image line, and the laser's line across the target.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "fovx/geometry/types.hpp"

namespace fovx {

/// d(ab, e) = ‖eb × ab‖ / ‖ab‖, the distance of e from the line through a and b (pixels, ≥ 0).
/// a = b is rejected (InvalidArgument naming b).
/// spec: EQ-3.1
double point_line_distance_px(const Vec2& a, const Vec2& b, const Vec2& e);

/// The same with a sign: ((b − a) × (e − a)) / ‖b − a‖, positive when e lies clockwise of a → b in the
/// image (x right, y down), i.e. to the right of the direction a → b as the image is seen.
/// spec: EQ-3.1
double signed_point_line_distance_px(const Vec2& a, const Vec2& b, const Vec2& e);

/// E = m0 + n·(n·(u − m0)) / (n·n): the foot of the perpendicular from u onto the line m0 + λ·n.
/// n = 0 is rejected (naming n); where n·n or n·(u − m0) leaves the doubles, the same foot from n/‖n‖.
/// spec: EQ-3.3
Vec3 projection_onto_line(const Vec3& m0, const Vec3& n, const Vec3& u);

/// A line m0 + λ·n with unit n.
struct Line3 {
  Vec3 m0 = Vec3::Zero();
  Vec3 n = Vec3::UnitX();
};

/// Where the beam from the scanner's origin through p_l meets the line, both in the scan plane x–z of
/// l: the option of ERR-3.5 (the depth averaged by the line, the beam angle kept). A beam parallel to
/// the line (within 1e-12) is rejected naming p_l.
/// spec: ALG-target-laser-features
Vec3 beam_meeting_line(const Line3& line, const Vec3& p_l);

/// The least-squares line through points by principal component analysis: through their mean along
/// the eigenvector of the largest eigenvalue of their scatter matrix (sign: n·(last − first) ≥ 0). At
/// least two distinct finite points (else InvalidArgument naming points).
/// spec: ALG-regression-line
Line3 regression_line(const std::vector<Vec3>& points);

}  // namespace fovx
