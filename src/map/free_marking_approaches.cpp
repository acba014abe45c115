#include "fovx/map/free_marking_approaches.hpp"

#include <cmath>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/map/mapping_work.hpp"
#include "fovx/map/occupancy.hpp"

namespace fovx {

ApproachParameters approach_preset(const std::string& preset) {
  using A = FreeMarkingApproach;
  if (preset == "plain") return ApproachParameters{A::plain, preset, 0, 0, {}};
  if (preset == "andert") return ApproachParameters{A::andert, preset, 0, 0, {}};
  if (preset == "A2" || preset == "A3") return ApproachParameters{A::A, preset, preset[1] - '1', 0, {}};
  if (preset.size() == 2 && preset[0] == 'B' && preset[1] >= '1' && preset[1] <= '4') {
    return ApproachParameters{A::B, preset, 0, 20 * (preset[1] - '0'), {}};
  }
  if (preset.size() == 2 && preset[0] == 'C' && preset[1] >= '1' && preset[1] <= '4') {
    return ApproachParameters{A::C, preset, 0, 0, approach_c_preset(preset[1] - '0')};
  }
  std::string known;
  for (const auto& name : approach_preset_names()) known += (known.empty() ? "" : ", ") + name;
  throw InvalidArgument("preset", "'" + preset + "' is none of " + known);
}

std::vector<std::string> approach_preset_names() { return {"plain", "A2", "A3", "B1", "B2", "B3", "B4", "andert", "C1", "C2", "C3", "C4"}; }

namespace {

double insert_resolution(double resolution_m, const ApproachParameters& config) {
  require_positive(resolution_m, "resolution_m");
  if (config.approach == FreeMarkingApproach::A && (config.a_extra_levels < 1 || config.a_extra_levels > 4)) {
    throw InvalidArgument("a_extra_levels", "must lie in [1, 4]");
  }
  if (config.approach == FreeMarkingApproach::B && config.b_buffered_scans < 1) {
    throw InvalidArgument("b_buffered_scans", "must be ≥ 1");
  }
  return resolution_m / std::pow(2.0, config.a_extra_levels);
}

}  // namespace

FreeMarkingMapper::FreeMarkingMapper(double resolution_m, ApproachParameters config, InverseSensorModel model, bool clamping)
    : resolution_m_(resolution_m),
      config_(std::move(config)),
      model_(model),
      map_(insert_resolution(resolution_m, config_), clamping, model.p_unknown) {}

MapStatistics FreeMarkingMapper::statistics() const {
  MapStatistics s = statistics_;
  s.cell_updates = map_.cell_updates();
  return s;
}

void FreeMarkingMapper::add_scan(const ScanRays& scan) {
  integrate(scan);
  require_tree_within_limit(map_.node_count(), TreeLimit{resolution_m_, statistics_.scans});
}

void FreeMarkingMapper::integrate(const ScanRays& scan) {
  ++statistics_.scans;
  statistics_.rays += static_cast<long long>(scan.rays.size());
  const FreeMarkingRule plain = FreeMarkingRule::plain();
  switch (config_.approach) {
    case FreeMarkingApproach::plain:
    case FreeMarkingApproach::A:
      for (const LaserRay& ray : scan.rays) map_.integrate_ray(ray.origin_o, ray.end_o, model_, plain);
      return;
    case FreeMarkingApproach::C: {
      const FreeMarkingRule rule = FreeMarkingRule::approach_c(config_.c_tolerances);
      for (const LaserRay& ray : scan.rays) map_.integrate_ray(ray.origin_o, ray.end_o, model_, rule);
      return;
    }
    case FreeMarkingApproach::andert: {
      std::vector<std::vector<CellUpdate>> rays;
      for (const LaserRay& ray : scan.rays) rays.push_back(ray_update(ray.origin_o, ray.end_o, map_.resolution_m(), model_));
      map_.integrate_updates(andert_scan_updates(rays));
      return;
    }
    case FreeMarkingApproach::B: {
      if (scan.rays.empty()) return;
      std::vector<Vec3> points;
      points.reserve(scan.rays.size());
      for (const LaserRay& ray : scan.rays) points.push_back(ray.end_o);
      buffered_points_.push_back(std::move(points));
      if (static_cast<int>(buffered_points_.size()) > config_.b_buffered_scans) buffered_points_.pop_front();
      // One sensor origin for the whole buffer: the newest scan's (§3.2.2; Fig. 3.20 blames it).
      const Vec3 origin = scan.rays[scan.rays.size() / 2].origin_o;
      for (const auto& buffered : buffered_points_) {
        for (const Vec3& p : buffered) map_.integrate_ray(origin, p, model_, plain);
      }
      return;
    }
  }
}

std::unique_ptr<octomap::OcTree> FreeMarkingMapper::map_at_resolution() const {
  const octomap::OcTree& tree = map_.tree();
  if (config_.a_extra_levels == 0) return std::make_unique<octomap::OcTree>(tree);
  auto map = std::make_unique<octomap::OcTree>(resolution_m_);
  map->setClampingThresMin(tree.getClampingThresMin());
  map->setClampingThresMax(tree.getClampingThresMax());
  const auto depth = static_cast<unsigned char>(tree.getTreeDepth() - static_cast<unsigned>(config_.a_extra_levels));
  for (auto it = tree.begin_leafs(depth), end = tree.end_leafs(); it != end; ++it) {
    // A leaf above the read-out depth stands for all its cells; OctoMap keeps inner nodes at the
    // maximum of their children (EQ-2.63), which is what approach A reads.
    const double size = it.getSize();
    const int cells = std::max(1, static_cast<int>(std::lround(size / resolution_m_)));
    const octomap::point3d corner = it.getCoordinate() - octomap::point3d(0.5f * static_cast<float>(size), 0.5f * static_cast<float>(size),
                                                                          0.5f * static_cast<float>(size));
    for (int x = 0; x < cells; ++x) {
      for (int y = 0; y < cells; ++y) {
        for (int z = 0; z < cells; ++z) {
          const octomap::point3d centre =
              corner + octomap::point3d(static_cast<float>((x + 0.5) * resolution_m_), static_cast<float>((y + 0.5) * resolution_m_),
                                        static_cast<float>((z + 0.5) * resolution_m_));
          map->setNodeValue(centre, it->getLogOdds(), /*lazy_eval=*/true);
        }
      }
    }
  }
  map->updateInnerOccupancy();
  map->prune();
  return map;
}

}  // namespace fovx
