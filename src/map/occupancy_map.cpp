#include "map/occupancy_map.hpp"

#include "core/invalid_argument.hpp"
#include "core/require.hpp"
#include "map/occupancy.hpp"
#include "map/octree_integration.hpp"

namespace fovx {
namespace {

std::vector<CellSymbol> symbols_before(const std::vector<CellUpdate>& updates, bool hit, const OccupancyMap& map) {
  std::vector<CellSymbol> symbols;
  symbols.reserve(updates.size());
  for (std::size_t k = 0; k < updates.size(); ++k) {
    const bool occupied = map.is_occupied(octree_key(updates[k].key));
    symbols.push_back(hit && k + 1 == updates.size() ? CellSymbol::end
                      : occupied                      ? CellSymbol::occupied
                                                      : CellSymbol::free_or_unknown);
  }
  return symbols;
}

}  // namespace

OccupancyMap::OccupancyMap(double resolution_m, bool clamping, OccupiedCellTracking tracking, double p_unknown)
    : tracking_(tracking), p_unknown_(p_unknown) {
  require_positive(resolution_m, "resolution_m");
  require_in_range(p_unknown, 0.0, 1.0, "p_unknown");
  if (p_unknown == 0.0 || p_unknown == 1.0) throw InvalidArgument("p_unknown", "must lie strictly inside (0, 1)");
  tree_ = std::make_unique<octomap::OcTree>(resolution_m);
  configure_clamping(*tree_, clamping);
}

const octomap::OcTree& OccupancyMap::tree() const {
  if (inner_nodes_stale_) {
    settle_inner_nodes(*tree_);
    inner_nodes_stale_ = false;
  }
  return *tree_;
}

bool OccupancyMap::is_occupied(const octomap::OcTreeKey& key) const {
  if (tracking_ != OccupiedCellTracking::on) throw InvalidArgument("tracking", "the map does not track its occupied cells");
  return occupied_.count(key) > 0;
}

void OccupancyMap::integrate_updates(const std::vector<CellUpdate>& updates) {
  cell_updates_ += static_cast<long long>(updates.size());
  inner_nodes_stale_ = inner_nodes_stale_ || !updates.empty();
  IntegrationOptions lazy;
  lazy.lazy_inner_nodes = true;
  if (tracking_ == OccupiedCellTracking::off) {
    fovx::integrate_updates(*tree_, updates, lazy);
    return;
  }
  const double occupied_above = log_odds(p_unknown_);
  integrate_updates_visiting(*tree_, updates, lazy, [&](const octomap::OcTreeKey& key, const octomap::OcTreeNode& node) {
    if (node.getLogOdds() > occupied_above) occupied_.insert(key);
    else occupied_.erase(key);
  });
}

void OccupancyMap::integrate_ray(const Vec3& origin_o, const Vec3& end_o, const InverseSensorModel& model,
                                 const FreeMarkingRule& rule) {
  std::vector<CellUpdate> updates = ray_update(origin_o, end_o, tree_->getResolution(), model);
  if (!rule.conditional) {
    integrate_updates(updates);
    return;
  }
  if (tracking_ != OccupiedCellTracking::on) throw InvalidArgument("rule", "approach C needs a map that tracks its occupied cells");
  if (model.p_unknown != p_unknown_) throw InvalidArgument("model.p_unknown", "must be the map's p_unknown for approach C");
  const bool hit = (end_o - origin_o).norm() <= model.z_max_m;
  const FreeMarkingOutcome outcome = conditional_free_marking(symbols_before(updates, hit, *this), rule.tolerances);
  std::vector<CellUpdate> applied;
  applied.reserve(updates.size());
  for (std::size_t k = 0; k < updates.size(); ++k) {
    if (!outcome.applied[k]) continue;
    if (rule.keep_occupied && updates[k].p < p_unknown_ && is_occupied(octree_key(updates[k].key))) continue;
    applied.push_back(updates[k]);
  }
  integrate_updates(applied);
}

}  // namespace fovx
