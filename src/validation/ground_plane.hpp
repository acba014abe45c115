#pragma once
// spec: ALG-ground-plane (spec/4.6-validation.md) — §4.6.2, Fig. 4.35: the plane E_G through the laser's
// hits on the ground, and how well it fits them.

#include <vector>

#include "fovx/fusion/segment_planes.hpp"

namespace fovx {

/// E_G and Fig. 4.35's statistics of the hits' orthogonal distances from it.
struct GroundPlaneFit {
  Plane plane;            ///< the PCA plane (EQ-4.4–4.7) through the hits
  int count = 0;          ///< hits used
  double share = 0.0;     ///< count / total_hits
  double max_m = 0.0;     ///< largest orthogonal distance
  double median_m = 0.0;  ///< quantiles by linear interpolation between order statistics (numpy's default)
  double upper_quartile_m = 0.0;
};

/// The fit through the ground hits in o, of total_hits hits in all. At least three points that do not lie
/// on one line (an InvalidArgument naming ground_hits_o otherwise, or a non-finite point); total_hits ≥
/// their number (naming total_hits).
/// spec: ALG-ground-plane
GroundPlaneFit ground_plane_fit(const std::vector<Vec3>& ground_hits_o, long long total_hits);

/// The q-quantile (q ∈ [0, 1]) of values by linear interpolation between the order statistics at
/// (n − 1)·q; values must not be empty (naming values).
/// spec: ALG-ground-plane
double interpolated_quantile(std::vector<double> values, double q);

}  // namespace fovx
