#include "fovx/map/occupancy_map.hpp"

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/map/occupancy.hpp"
#include "fovx/map/octree_integration.hpp"
#include "fovx/map/octree_path.hpp"

namespace fovx {
namespace {

// A cell is occupied when its leaf's log-odds exceed l(p_unknown) (EQ-3.5's symbol O); a cell the tree
// does not hold is unknown.
bool is_occupied_leaf(const octomap::OcTreeNode* leaf, double occupied_above_log_odds) {
  return leaf != nullptr && leaf->getLogOdds() > occupied_above_log_odds;
}

// EQ-3.5's symbols of the ray's cells before the ray, and each cell's leaf where the tree holds one at
// the leaves' depth. The cells are neighbours in the tree: one path walks them all.
struct CellsBefore {
  std::vector<CellSymbol> symbols;
  std::vector<bool> occupied;
  std::vector<octomap::OcTreeNode*> leaves;
};

CellsBefore cells_before(const std::vector<CellUpdate>& updates, bool hit, octomap::OcTree& tree, double occupied_above_log_odds) {
  OctreePath path(tree);
  CellsBefore before;
  before.symbols.reserve(updates.size());
  before.occupied.reserve(updates.size());
  before.leaves.reserve(updates.size());
  for (std::size_t k = 0; k < updates.size(); ++k) {
    octomap::OcTreeNode* leaf = path.search(octree_key(updates[k].key));
    const bool occupied = is_occupied_leaf(leaf, occupied_above_log_odds);
    before.occupied.push_back(occupied);
    before.leaves.push_back(path.end_depth() == OctreePath::kLeafDepth ? leaf : nullptr);
    before.symbols.push_back(hit && k + 1 == updates.size() ? CellSymbol::end
                             : occupied                     ? CellSymbol::occupied
                                                            : CellSymbol::free_or_unknown);
  }
  return before;
}

}  // namespace

OccupancyMap::OccupancyMap(double resolution_m, bool clamping, double p_unknown) : p_unknown_(p_unknown) {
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
  OctreePath path(*tree_);
  return is_occupied_leaf(path.search(key), log_odds(p_unknown_));
}

void OccupancyMap::integrate_updates(const std::vector<CellUpdate>& updates) { integrate_updates(updates, {}); }

void OccupancyMap::integrate_updates(const std::vector<CellUpdate>& updates, const std::vector<octomap::OcTreeNode*>& known_leaves) {
  cell_updates_ += static_cast<long long>(updates.size());
  inner_nodes_stale_ = inner_nodes_stale_ || !updates.empty();
  IntegrationOptions lazy;
  lazy.lazy_inner_nodes = true;
  fovx::integrate_updates(*tree_, updates, lazy, known_leaves);
}

void OccupancyMap::integrate_ray(const Vec3& origin_o, const Vec3& end_o, const InverseSensorModel& model, const FreeMarkingRule& rule) {
  std::vector<CellUpdate> updates = ray_update(origin_o, end_o, tree_->getResolution(), model);
  if (!rule.conditional) {
    integrate_updates(updates);
    return;
  }
  const RuledUpdates applied = conditional_updates(updates, (end_o - origin_o).norm() <= model.z_max_m, model, rule);
  integrate_updates(applied.updates, applied.leaves);
}

std::vector<CellUpdate> OccupancyMap::ray_updates(const Vec3& origin_o, const Vec3& end_o, const InverseSensorModel& model,
                                                  const FreeMarkingRule& rule) const {
  std::vector<CellUpdate> updates = ray_update(origin_o, end_o, tree_->getResolution(), model);
  if (!rule.conditional) return updates;
  return conditional_updates(updates, (end_o - origin_o).norm() <= model.z_max_m, model, rule).updates;
}

OccupancyMap::RuledUpdates OccupancyMap::conditional_updates(const std::vector<CellUpdate>& updates, bool hit,
                                                             const InverseSensorModel& model, const FreeMarkingRule& rule) const {
  if (model.p_unknown != p_unknown_) throw InvalidArgument("model.p_unknown", "must be the map's p_unknown for approach C");
  const double occupied_above = log_odds(p_unknown_);
  const CellsBefore before = cells_before(updates, hit, *tree_, occupied_above);
  const FreeMarkingOutcome outcome = conditional_free_marking(before.symbols, rule.tolerances);
  RuledUpdates applied;
  applied.updates.reserve(updates.size());
  applied.leaves.reserve(updates.size());
  for (std::size_t k = 0; k < updates.size(); ++k) {
    if (!outcome.applied[k]) continue;
    if (rule.keep_occupied && updates[k].p < p_unknown_ && before.occupied[k]) continue;
    applied.updates.push_back(updates[k]);
    applied.leaves.push_back(before.leaves[k]);
  }
  return applied;
}

}  // namespace fovx
