// The map owner: one tree, rays with their own model and rule, and approach C's set of occupied cells
// true whoever wrote (spec/3.2-free-marking.md, "The map owner").
#include <catch2/catch.hpp>
#include <rapidcheck/catch.h>
#include <set>
#include <sstream>

#include "core/stderr_silenced.hpp"
#include "map/occupancy.hpp"
#include "map/occupancy_map.hpp"
#include "map/octree_integration.hpp"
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
  CHECK(fovx::test::rejected_argument([&] { map.integrate_ray(Vec3::Zero(), Vec3(5, 0, 0), other, kC4); }) ==
        "model.p_unknown");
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
  for (int k = 0; k < 4; ++k) map.integrate_ray(Vec3(0.25, 0.25, 0.25), Vec3(9.2, 0.25, 0.25), approximation_model(), FreeMarkingRule::plain());
  CHECK_FALSE(map.is_occupied(cell));
  CHECK_FALSE(occupied_in_tree(map, cell));
  CHECK(map.cell_updates() == 11 + 4 * 19);  // cells 0 … 10 and 0 … 18 along x
}

TEST_CASE("the set of occupied cells is the tree's under any mix of writers", "[map][property]") {
  rc::prop("random rays of a C(4) laser and a plain weaker writer", [] {
    OccupancyMap map(0.5, *rc::gen::arbitrary<bool>());
    const InverseSensorModel laser = inverse_model_presets::laser_hit_p08();
    std::set<std::array<unsigned, 3>> touched;
    const int rays = *rc::gen::inRange(1, 30);
    for (int k = 0; k < rays; ++k) {
      const Vec3 origin = *fovx::test::vec3_in(-1, 1), end = *fovx::test::vec3_in(-12, 12);
      const bool fused = *rc::gen::arbitrary<bool>();
      map.integrate_ray(origin, end, fused ? approximation_model() : laser, fused ? FreeMarkingRule::plain() : kC4);
      for (const CellUpdate& u : ray_update(origin, end, 0.5, laser)) {
        touched.insert({static_cast<unsigned>(u.key.x()), static_cast<unsigned>(u.key.y()), static_cast<unsigned>(u.key.z())});
      }
    }
    for (const auto& k : touched) {
      const octomap::OcTreeKey key(static_cast<octomap::key_type>(k[0]), static_cast<octomap::key_type>(k[1]),
                                   static_cast<octomap::key_type>(k[2]));
      RC_ASSERT(map.is_occupied(key) == occupied_in_tree(map, key));
    }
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
