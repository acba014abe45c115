// The map owner: one tree, rays with their own model and rule, and approach C's automaton reading each
// cell's state from the tree whoever wrote it (spec/3.2-free-marking.md, "The map owner").
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <sstream>

#include "fovx/io/stderr_silenced.hpp"
#include "fovx/map/occupancy.hpp"
#include "fovx/map/occupancy_map.hpp"
#include "fovx/map/octree_integration.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;

namespace {

const FreeMarkingRule kC4 = FreeMarkingRule::approach_c(FreeMarkingTolerances{2, 8});

// A weaker model, as an approximated point of §4.5 would carry: wider σ, lower peak.
InverseSensorModel approximation_model() {
  InverseSensorModel m = inverse_model_presets::laser_hit_p08();
  m.sigma_m = 0.2;
  m.eta = 0.5 * m.eta;
  return m;
}

bool occupied_in_tree(const OccupancyMap& map, const octomap::OcTreeKey& key) {
  const octomap::OcTreeNode* node = map.tree().search(key);
  return node != nullptr && node->getLogOdds() > log_odds(0.5);
}

}  // namespace

TEST_CASE("a conditional rule needs a model with the map's p_unknown", "[map][analytic]") {
  const InverseSensorModel laser = inverse_model_presets::laser_hit_p08();
  OccupancyMap map(0.5, true);
  InverseSensorModel other = laser;
  other.p_unknown = 0.45;
  CHECK(fovx::test::rejected_argument([&] { map.integrate_ray(Vec3::Zero(), Vec3(5, 0, 0), other, kC4); }) == "model.p_unknown");
  CHECK(fovx::test::rejected_argument([] { OccupancyMap(0.0, true); }) == "resolution_m");
}

TEST_CASE("a plain writer's ray through a cell clears it for the conditional writer too", "[map][analytic]") {
  // The laser's hit at 5.2 m occupies the cell [5, 5.5) m; a weaker ray of another writer ending at 9.2 m
  // passes through it plain and lowers it to free; the next conditional laser ray reads it as free.
  const InverseSensorModel laser = inverse_model_presets::laser_hit_p08();
  OccupancyMap map(0.5, false);
  map.integrate_ray(Vec3(0.25, 0.25, 0.25), Vec3(5.2, 0.25, 0.25), laser, kC4);
  const octomap::OcTreeKey cell = map.tree().coordToKey(octomap::point3d(5.2f, 0.25f, 0.25f));
  CHECK(map.is_occupied(cell));
  // p = 0.8 once: l = 1.386; p_free = 0.4 four times: 4·(−0.405) = −1.62 < −1.386.
  for (int k = 0; k < 4; ++k)
    map.integrate_ray(Vec3(0.25, 0.25, 0.25), Vec3(9.2, 0.25, 0.25), approximation_model(), FreeMarkingRule::plain());
  CHECK_FALSE(map.is_occupied(cell));
  CHECK_FALSE(occupied_in_tree(map, cell));
  CHECK(map.cell_updates() == 11 + 4 * 19);  // cells 0 … 10 and 0 … 18 along x
}

TEST_CASE("under any mix of writers the owner's tree is a replay that reads each cell's state from OctoMap", "[map][property]") {
  // The oracle: OctoMap's own tree, each ray's symbols read by OctoMap's search before the ray (EQ-3.5's
  // "the tree's states, whoever wrote them"), the automaton's applied updates integrated eagerly. The owner
  // walks one path and reuses the leaves it found; a stale or misread state would part the two trees.
  rc::prop("random rays of a C(4) laser and a plain weaker writer", [] {
    const bool clamping = *rc::gen::arbitrary<bool>();
    OccupancyMap map(0.5, clamping);
    octomap::OcTree replay(0.5);
    configure_clamping(replay, clamping);
    const InverseSensorModel laser = inverse_model_presets::laser_hit_p08();
    const int rays = *rc::gen::inRange(1, 120);
    bool dropped = false;
    for (int k = 0; k < rays; ++k) {
      // Short rays in a small box cross each other's cells often, so approach C meets occupied cells.
      const Vec3 origin = *fovx::test::vec3_in(-0.5, 0.5), end = *fovx::test::vec3_in(-3, 3);
      const bool fused = *rc::gen::arbitrary<bool>();
      const InverseSensorModel& model = fused ? approximation_model() : laser;
      map.integrate_ray(origin, end, model, fused ? FreeMarkingRule::plain() : kC4);
      std::vector<CellUpdate> updates = ray_update(origin, end, 0.5, model);
      if (!fused) {
        std::vector<CellSymbol> symbols;
        for (std::size_t c = 0; c < updates.size(); ++c) {
          const CellIndex& cell = updates[c].key;
          const octomap::OcTreeNode* node =
              replay.search(octomap::OcTreeKey(static_cast<octomap::key_type>(cell.x()), static_cast<octomap::key_type>(cell.y()),
                                               static_cast<octomap::key_type>(cell.z())));
          const bool occupied = node != nullptr && node->getLogOdds() > log_odds(0.5);
          symbols.push_back(c + 1 == updates.size() ? CellSymbol::end : occupied ? CellSymbol::occupied : CellSymbol::free_or_unknown);
        }
        const FreeMarkingOutcome outcome = conditional_free_marking(symbols, kC4.tolerances);
        std::vector<CellUpdate> applied;
        for (std::size_t c = 0; c < updates.size(); ++c) {
          if (outcome.applied[c]) applied.push_back(updates[c]);
        }
        dropped = dropped || applied.size() < updates.size();
        updates = applied;
      }
      integrate_updates(replay, updates);
    }
    std::ostringstream owner_bt, replay_bt;
    map.tree().writeBinaryConst(owner_bt);
    replay.writeBinaryConst(replay_bt);
    RC_ASSERT(owner_bt.str() == replay_bt.str());
    RC_CLASSIFY(dropped, "approach C withheld updates");
  });
}

TEST_CASE("the map with its inner nodes settled on reading is, byte for byte, the tree of eager updates",
          "[ALG-octree-integration][property]") {
  rc::prop("random rays, the tree read between them", [] {
    const bool clamping = *rc::gen::arbitrary<bool>();
    OccupancyMap map(0.5, clamping);
    octomap::OcTree eager(0.5);  // OctoMap's own upkeep of every ancestor on every update: the oracle
    configure_clamping(eager, clamping);
    const InverseSensorModel laser = inverse_model_presets::laser_hit_p08();
    const int rays = *rc::gen::inRange(1, 200);
    for (int k = 0; k < rays; ++k) {
      // Short rays from near the origin: cells reach the clamping bounds and whole octants prune.
      const Vec3 origin = *fovx::test::vec3_in(-0.5, 0.5), end = *fovx::test::vec3_in(-4, 4);
      map.integrate_ray(origin, end, laser, FreeMarkingRule::plain());
      integrate_updates(eager, ray_update(origin, end, 0.5, laser));
      if (*rc::gen::inRange(0, 10) == 0) RC_ASSERT(map.tree().size() == eager.size());  // settles, then more updates
    }
    std::ostringstream lazy_ot, eager_ot, lazy_bt, eager_bt;
    {
      const StderrSilenced quiet;  // OctoMap reports " done." for every tree it writes
      map.tree().write(lazy_ot);
      eager.write(eager_ot);
    }
    map.tree().writeBinaryConst(lazy_bt);
    eager.writeBinaryConst(eager_bt);
    RC_ASSERT(lazy_ot.str() == eager_ot.str());
    RC_ASSERT(lazy_bt.str() == eager_bt.str());
  });
}
