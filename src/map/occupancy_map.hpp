#pragma once
// spec: ALG-octree-integration, EQ-3.5 (spec/3.2-free-marking.md, "The map owner") — the one owner of
// an OcTree: every writer hands it a ray with its own inverse sensor model and free-marking rule (the
// raw laser with C(4), the approximated points of §4.5 with theirs), and approach C reads the cells'
// states from the tree before each ray, whoever wrote them. Outside code sees the tree read-only.

#include <octomap/OcTree.h>
#include <memory>
#include <vector>

#include "fovx/map/free_marking.hpp"
#include "fovx/map/ray_update.hpp"

namespace fovx {

/// How the updates of one ray reach the tree.
struct FreeMarkingRule {
  bool conditional = false;          ///< false: every update (plain); true: the automaton of approach C
  FreeMarkingTolerances tolerances;  ///< approach C's th_free, th_occ
  bool keep_occupied = false;        ///< also drop every update below p_unknown on a cell occupied before the ray

  static FreeMarkingRule plain() { return {}; }
  static FreeMarkingRule approach_c(FreeMarkingTolerances tolerances) { return {true, tolerances, false}; }
  /// Approach C whose rays never lower a cell the map holds occupied: the approximated points of §4.5
  /// cannot overrule what is there (ERR-4.19's option "keep").
  static FreeMarkingRule approach_c_keeping_occupied(FreeMarkingTolerances tolerances) { return {true, tolerances, true}; }
};

class OccupancyMap {
public:
  /// A map of cells of resolution_m; clamping as configure_clamping. A cell counts as occupied when its
  /// log-odds exceed l(p_unknown) (EQ-3.5's symbol O).
  OccupancyMap(double resolution_m, bool clamping, double p_unknown = 0.5);

  /// Integrates one measurement from origin to end (ALG-ray-update with model), its updates filtered by
  /// rule (approach C reads every cell's state before this ray, walking the ray's cells down the tree
  /// once: OctreePath). A conditional rule needs a model with the map's p_unknown (InvalidArgument
  /// naming model.p_unknown otherwise).
  void integrate_ray(const Vec3& origin_o, const Vec3& end_o, const InverseSensorModel& model, const FreeMarkingRule& rule);

  /// The updates integrate_ray would write for this ray now, without writing them: for a conditional
  /// rule those its automaton applies on the cells' states before the ray (the rays of one snapshot all
  /// read the map as it was before it, ALG-snapshot-cell-update). The same InvalidArgument.
  std::vector<CellUpdate> ray_updates(const Vec3& origin_o, const Vec3& end_o, const InverseSensorModel& model,
                                      const FreeMarkingRule& rule) const;

  /// Integrates updates in order (Andert's one update per cell and scan, EQ-3.4).
  void integrate_updates(const std::vector<CellUpdate>& updates);

  /// The tree with its inner nodes settled (settle_inner_nodes), as eager updates would have left it.
  const octomap::OcTree& tree() const;
  double resolution_m() const { return tree_->getResolution(); }
  /// The nodes the tree holds now, unsettled and unpruned ones included: what its memory grows with.
  std::size_t node_count() const { return tree_->size(); }
  /// The state approach C reads: the cell's leaf exceeds l(p_unknown); unknown cells are not occupied.
  bool is_occupied(const octomap::OcTreeKey& key) const;
  /// Updates written into the tree so far ("inserts"), reinsertions included.
  long long cell_updates() const { return cell_updates_; }

private:
  /// The updates a conditional rule applies, with each one's leaf where the search before the ray found
  /// one at the leaves' depth (nullptr otherwise); hit: the ray ends in a measured point.
  struct RuledUpdates {
    std::vector<CellUpdate> updates;
    std::vector<octomap::OcTreeNode*> leaves;
  };
  RuledUpdates conditional_updates(const std::vector<CellUpdate>& updates, bool hit, const InverseSensorModel& model,
                                   const FreeMarkingRule& rule) const;

  /// With each update's leaf where a search before the ray found one at the leaves' depth.
  void integrate_updates(const std::vector<CellUpdate>& updates, const std::vector<octomap::OcTreeNode*>& known_leaves);

  std::unique_ptr<octomap::OcTree> tree_;
  /// The updates leave the inner nodes to the next read of tree(): OctoMap's upkeep of every ancestor
  /// on every update would be most of the time of mapping (docs/mapping.md).
  mutable bool inner_nodes_stale_ = false;
  double p_unknown_;
  long long cell_updates_ = 0;
};

}  // namespace fovx
