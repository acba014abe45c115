#include "map/free_marking_approaches.hpp"

#include <cmath>

#include "core/invalid_argument.hpp"
#include "core/require.hpp"
#include "map/occupancy.hpp"

namespace fovx {
namespace {

}  // namespace

ApproachConfig approach_preset(const std::string& preset) {
  using A = FreeMarkingApproach;
  if (preset == "plain") return ApproachConfig{A::plain, preset, 0, 0, {}};
  if (preset == "andert") return ApproachConfig{A::andert, preset, 0, 0, {}};
  if (preset == "A2" || preset == "A3") return ApproachConfig{A::A, preset, preset[1] - '1', 0, {}};
  if (preset.size() == 2 && preset[0] == 'B' && preset[1] >= '1' && preset[1] <= '4') {
    return ApproachConfig{A::B, preset, 0, 20 * (preset[1] - '0'), {}};
  }
  if (preset.size() == 2 && preset[0] == 'C' && preset[1] >= '1' && preset[1] <= '4') {
    return ApproachConfig{A::C, preset, 0, 0, approach_c_preset(preset[1] - '0')};
  }
  std::string known;
  for (const auto& name : approach_preset_names()) known += (known.empty() ? "" : ", ") + name;
  throw InvalidArgument("preset", "'" + preset + "' is none of " + known);
}

std::vector<std::string> approach_preset_names() {
  return {"plain", "A2", "A3", "B1", "B2", "B3", "B4", "andert", "C1", "C2", "C3", "C4"};
}

FreeMarkingMapper::FreeMarkingMapper(double resolution_m, ApproachConfig config, InverseSensorModel model, bool clamping)
    : resolution_m_(resolution_m), config_(std::move(config)), model_(model) {
  require_positive(resolution_m, "resolution_m");
  if (config_.approach == FreeMarkingApproach::A && (config_.a_extra_levels < 1 || config_.a_extra_levels > 4)) {
    throw InvalidArgument("a_extra_levels", "must lie in [1, 4]");
  }
  if (config_.approach == FreeMarkingApproach::B && config_.b_buffered_scans < 1) {
    throw InvalidArgument("b_buffered_scans", "must be ≥ 1");
  }
  const double insert_resolution = resolution_m / std::pow(2.0, config_.a_extra_levels);
  tree_ = std::make_unique<octomap::OcTree>(insert_resolution);
  configure_clamping(*tree_, clamping);
}

void FreeMarkingMapper::apply(const std::vector<CellUpdate>& updates) {
  integrate_updates(*tree_, updates);
  statistics_.cell_updates += static_cast<long long>(updates.size());
}

void FreeMarkingMapper::apply_tracking_occupancy(const std::vector<CellUpdate>& updates) {
  const double occupied_above = log_odds(model_.p_unknown);
  integrate_updates_visiting(*tree_, updates, {}, [&](const octomap::OcTreeKey& key, const octomap::OcTreeNode& node) {
    if (node.getLogOdds() > occupied_above) occupied_.insert(key);
    else occupied_.erase(key);
  });
  statistics_.cell_updates += static_cast<long long>(updates.size());
}

void FreeMarkingMapper::insert_ray(const Vec3& origin, const Vec3& end) {
  apply(ray_update(origin, end, tree_->getResolution(), model_));
}

void FreeMarkingMapper::insert_ray_conditionally(const Vec3& origin, const Vec3& end) {
  const std::vector<CellUpdate> updates = ray_update(origin, end, tree_->getResolution(), model_);
  const bool hit = (end - origin).norm() <= model_.z_max_m;
  std::vector<CellSymbol> symbols;
  symbols.reserve(updates.size());
  for (std::size_t k = 0; k < updates.size(); ++k) {
    const bool occupied = occupied_.count(octree_key(updates[k].key)) > 0;
    symbols.push_back(hit && k + 1 == updates.size() ? CellSymbol::end
                      : occupied                      ? CellSymbol::occupied
                                                      : CellSymbol::free_or_unknown);
  }
  const FreeMarkingOutcome outcome = conditional_free_marking(symbols, config_.c_tolerances);
  std::vector<CellUpdate> applied;
  applied.reserve(updates.size());
  for (std::size_t k = 0; k < updates.size(); ++k) {
    if (outcome.applied[k]) applied.push_back(updates[k]);
  }
  apply_tracking_occupancy(applied);
}

void FreeMarkingMapper::add_scan(const ScanRays& scan) {
  if (scan.origins_o.size() != scan.ends_o.size()) throw InvalidArgument("scan", "needs one origin per end point");
  ++statistics_.scans;
  statistics_.rays += static_cast<long long>(scan.ends_o.size());
  switch (config_.approach) {
    case FreeMarkingApproach::plain:
    case FreeMarkingApproach::A:
      for (std::size_t k = 0; k < scan.ends_o.size(); ++k) insert_ray(scan.origins_o[k], scan.ends_o[k]);
      return;
    case FreeMarkingApproach::C:
      for (std::size_t k = 0; k < scan.ends_o.size(); ++k) insert_ray_conditionally(scan.origins_o[k], scan.ends_o[k]);
      return;
    case FreeMarkingApproach::andert: {
      std::vector<std::vector<CellUpdate>> rays;
      for (std::size_t k = 0; k < scan.ends_o.size(); ++k) {
        rays.push_back(ray_update(scan.origins_o[k], scan.ends_o[k], tree_->getResolution(), model_));
      }
      apply(andert_scan_updates(rays));
      return;
    }
    case FreeMarkingApproach::B: {
      if (scan.ends_o.empty()) return;
      buffered_points_.push_back(scan.ends_o);
      if (static_cast<int>(buffered_points_.size()) > config_.b_buffered_scans) buffered_points_.pop_front();
      // One sensor origin for the whole buffer: the newest scan's (§3.2.2; Fig. 3.20 blames it).
      const Vec3 origin = scan.origins_o[scan.origins_o.size() / 2];
      for (const auto& points : buffered_points_) {
        for (const Vec3& p : points) insert_ray(origin, p);
      }
      return;
    }
  }
}

std::unique_ptr<octomap::OcTree> FreeMarkingMapper::map_at_resolution() const {
  if (config_.a_extra_levels == 0) return std::make_unique<octomap::OcTree>(*tree_);
  auto map = std::make_unique<octomap::OcTree>(resolution_m_);
  map->setClampingThresMin(tree_->getClampingThresMin());
  map->setClampingThresMax(tree_->getClampingThresMax());
  const unsigned depth = tree_->getTreeDepth() - static_cast<unsigned>(config_.a_extra_levels);
  for (auto it = tree_->begin_leafs(depth), end = tree_->end_leafs(); it != end; ++it) {
    // A leaf above the read-out depth stands for all its cells; OctoMap keeps inner nodes at the
    // maximum of their children (EQ-2.63), which is what approach A reads.
    const double size = it.getSize();
    const int cells = std::max(1, static_cast<int>(std::lround(size / resolution_m_)));
    const octomap::point3d corner = it.getCoordinate() - octomap::point3d(0.5f * static_cast<float>(size), 0.5f * static_cast<float>(size), 0.5f * static_cast<float>(size));
    for (int x = 0; x < cells; ++x) {
      for (int y = 0; y < cells; ++y) {
        for (int z = 0; z < cells; ++z) {
          const octomap::point3d centre = corner + octomap::point3d(static_cast<float>((x + 0.5) * resolution_m_),
                                                                    static_cast<float>((y + 0.5) * resolution_m_),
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
