#pragma once
// spec: ALG-plane-merging (spec/4.4-cooperative-fusion.md) — §4.4.3: segments whose points do not define a
// plane of their own join the significant segment whose plane they fit best.

#include <vector>

#include "fovx/fusion/segment_planes.hpp"

namespace fovx {

struct MergeParameters {
  PlaneParameters plane;
  double sigma_l_m = 0.01;     ///< the laser's σ_l: ALG-plane-conditions' noise
  double threshold_m2 = 1e-4;  ///< τ_merge on ΔVar, a variance (ERR-4.8); σ_l² by default
};

/// One plane of the snapshot: the union of the point sets of its segments.
struct MergedPlane {
  std::vector<int> segments;  ///< the significant segment first, then those merged into it, in merge order
  std::vector<Vec3> points_c;
  PrincipalComponents<3> components;
};

struct MergeResult {
  std::vector<MergedPlane> planes;                   ///< one per significant segment, in segment order
  std::vector<int> plane_of_segment;                 ///< index into planes, −1 for a removed segment
  std::vector<PlaneCondition> condition_of_segment;  ///< of its own points (too_few_points for none)
  int too_few_points = 0;                            ///< segments failing ALG-plane-conditions, by reason
  int collinear = 0;
  int merged = 0;     ///< non-significant segments that joined a plane
  int ambiguous = 0;  ///< still without a plane: removed (ERR-4.17)
};

/// ΔVar = Var(C_A ∪ C_B) − Var(C_A), Var of EQ-4.8.
/// spec: ALG-plane-merging
double variance_change_m2(const std::vector<Vec3>& plane_points_c, const std::vector<Vec3>& segment_points_c);

/// Significant segments (ALG-plane-conditions) each found a plane; every other segment with points, in
/// order, joins the plane with the smallest ΔVar ≤ τ_merge (ties: the lower number), which then holds the
/// union; the rest are removed.
/// spec: ALG-plane-merging
MergeResult merged_planes(const std::vector<std::vector<Vec3>>& segment_points_c, const MergeParameters& parameters);

}  // namespace fovx
