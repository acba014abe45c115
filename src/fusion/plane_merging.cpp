#include "fovx/fusion/plane_merging.hpp"

#include "fovx/core/require.hpp"

namespace fovx {
namespace {

std::vector<Vec3> joined(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  std::vector<Vec3> all = a;
  all.insert(all.end(), b.begin(), b.end());
  return all;
}

// ΔVar with Var(C_A) from the components the plane already holds: they are those of its points.
double variance_change_m2(const MergedPlane& plane, const std::vector<Vec3>& segment_points_c) {
  return plane_variance_m2(principal_components_of_union(plane.points_c, segment_points_c)) - plane_variance_m2(plane.components);
}

}  // namespace

double variance_change_m2(const std::vector<Vec3>& plane_points_c, const std::vector<Vec3>& segment_points_c) {
  return variance_change_m2(MergedPlane{{}, plane_points_c, principal_components(plane_points_c)}, segment_points_c);
}

MergeResult merged_planes(const std::vector<std::vector<Vec3>>& segment_points_c, const MergeParameters& parameters) {
  require_non_negative(parameters.threshold_m2, "parameters.threshold_m2");
  MergeResult result;
  result.plane_of_segment.assign(segment_points_c.size(), -1);
  std::vector<int> waiting;
  for (std::size_t s = 0; s < segment_points_c.size(); ++s) {
    const std::vector<Vec3>& points = segment_points_c[s];
    if (points.empty()) {
      result.condition_of_segment.push_back(PlaneCondition::too_few_points);
      ++result.too_few_points;
      continue;
    }
    const PrincipalComponents<3> components = principal_components(points);
    const PlaneCondition condition = plane_condition(components, parameters.sigma_l_m, parameters.plane);
    result.condition_of_segment.push_back(condition);
    if (condition == PlaneCondition::defined) {
      result.plane_of_segment[s] = static_cast<int>(result.planes.size());
      result.planes.push_back(MergedPlane{{static_cast<int>(s)}, points, components});
      continue;
    }
    ++(condition == PlaneCondition::collinear ? result.collinear : result.too_few_points);
    waiting.push_back(static_cast<int>(s));
  }
  for (const int s : waiting) {
    const std::vector<Vec3>& points = segment_points_c[static_cast<std::size_t>(s)];
    int best = -1;
    double best_change = parameters.threshold_m2;
    for (std::size_t p = 0; p < result.planes.size(); ++p) {
      const double change = variance_change_m2(result.planes[p], points);
      if (change < best_change || (best < 0 && change == best_change)) {
        best = static_cast<int>(p);
        best_change = change;
      }
    }
    if (best < 0) continue;
    MergedPlane& plane = result.planes[static_cast<std::size_t>(best)];
    plane.segments.push_back(s);
    plane.points_c = joined(plane.points_c, points);
    plane.components = principal_components(plane.points_c);
    result.plane_of_segment[static_cast<std::size_t>(s)] = best;
    ++result.merged;
  }
  result.ambiguous = static_cast<int>(segment_points_c.size()) - static_cast<int>(result.planes.size()) - result.merged;
  return result;
}

}  // namespace fovx
