#include "fovx/pipeline/truth_points.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "fovx/pipeline/dataset_rays.hpp"

namespace fovx {
namespace {

bool on_a_ground(const Vec3& p_o, const GroundSelection& ground) {
  return std::any_of(ground.grounds.begin(), ground.grounds.end(), [&](const sim::GroundPlane& g) {
    return std::abs(p_o.z() - sim::ground_down_at(g, p_o.x(), p_o.y())) <= ground.tolerance_m;
  });
}

}  // namespace

std::vector<Vec3> ground_hits_o(const dataset::Dataset& data, const std::vector<ScanRays>& scans, const GroundSelection& ground) {
  std::map<std::pair<int, int>, const dataset::BeamTruth*> truth_of;
  if (data.truth) {
    for (const dataset::BeamTruth& b : data.truth->beams) truth_of[{b.scan, b.beam}] = &b;
  }
  std::vector<Vec3> hits;
  for (const ScanRays& scan : scans) {
    for (const LaserRay& ray : scan.rays) {
      const auto found = truth_of.find({scan.scan, ray.beam});
      if (found == truth_of.end()) continue;
      const std::optional<Vec3> true_point = true_hit_point_o(data, *found->second);
      if (true_point && on_a_ground(*true_point, ground)) hits.push_back(ray.end_o);
    }
  }
  return hits;
}

std::vector<Vec3> laser_true_points_o(const dataset::Dataset& data, double max_range_m) {
  std::vector<Vec3> points;
  if (!data.truth) return points;
  for (const dataset::BeamTruth& b : data.truth->beams) {
    if (!(b.true_range_m <= max_range_m)) continue;
    if (const auto p = true_hit_point_o(data, b)) points.push_back(*p);
  }
  return points;
}

}  // namespace fovx
