// ALG-snapshot-cell-update: one snapshot's point rays as one update per cell, the largest p of EQ-3.4's
// rising-only grid, the rays evaluated on the map as it was before the snapshot.

#include <rapidcheck/catch.h>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <tuple>

#include "fovx/fusion/fused_integration.hpp"
#include "fovx/map/leaf_comparison.hpp"
#include "support/geometry_generators.hpp"

using namespace fovx;

namespace {

const InverseSensorModel kLaser = inverse_model_presets::laser_hit_p08();
const FreeMarkingRule kRuleC = FreeMarkingRule::approach_c(approach_c_preset(4));

PointRay ray_to(const Vec3& origin_o, const Vec3& end_o) { return PointRay{origin_o, end_o, kLaser, kLaser.eta, kLaser.eta}; }

// Every cell known to either tree is known to both with the same log-odds.
bool same_cells(const octomap::OcTree& a, const octomap::OcTree& b) {
  bool same = true;
  for_each_known_region(a, b, [&](const CellRegion& r) { same = same && r.log_odds_a && r.log_odds_b && *r.log_odds_a == *r.log_odds_b; });
  return same;
}

double log_odds_at(const OccupancyMap& map, double x_m) {
  const octomap::OcTreeNode* node = map.tree().search(x_m, 0.25, 0.25);
  REQUIRE(node != nullptr);
  return node->getLogOdds();
}

// A snapshot's rays: from near the camera's origin to points on a plane 4 to 20 m ahead, as the
// approximated points of one polygon lie; some end in the same cells, most cross others' cells.
rc::Gen<std::vector<PointRay>> snapshot_rays() {
  return rc::gen::exec([] {
    const Vec3 origin = *test::vec3_in(-0.2, 0.2);
    const double depth = *test::uniform(4.0, 20.0), tilt = *test::uniform(-0.6, 0.6);
    const int count = *rc::gen::inRange(1, 40);
    std::vector<PointRay> rays;
    for (int k = 0; k < count; ++k) {
      const double y = *test::uniform(-3.0, 3.0), z = *test::uniform(-2.0, 2.0);
      rays.push_back(ray_to(origin, Vec3(depth + tilt * y, y, z)));
    }
    return rays;
  });
}

// A map the laser has seen before the snapshot: a few rays with C(4), so that approach C's automaton has
// occupied cells to read.
OccupancyMap map_seen_by_laser(const std::vector<PointRay>& laser) {
  OccupancyMap map(0.5, true);
  for (const PointRay& r : laser) map.integrate_ray(r.origin_o, r.end_o, kLaser, kRuleC);
  return map;
}

}  // namespace

TEST_CASE("a hit and a ray through its cell: per cell the cell takes the hit once, per point both add",
          "[ALG-snapshot-cell-update][analytic]") {
  // Cells of 0.5 m along x. Ray A ends in [5, 5.5): p = 0.8 there (L's peak, the hit 0 from the chord's
  // midpoint); ray B ends in [8, 8.5) and crosses [5, 5.5) 3 m short of its hit, 100 σ away: p_free 0.4.
  // Both cross [0, 5) with 0.4. Per cell every cell takes the largest p once; per point the sums.
  const double l08 = std::log(0.8 / 0.2), l04 = std::log(0.4 / 0.6);
  const std::vector<PointRay> rays{ray_to(Vec3(0.1, 0.25, 0.25), Vec3(5.25, 0.25, 0.25)),
                                   ray_to(Vec3(0.1, 0.25, 0.25), Vec3(8.25, 0.25, 0.25))};
  for (const SnapshotWeight weight : {SnapshotWeight::per_cell, SnapshotWeight::per_point}) {
    OccupancyMap map(0.5, /*clamping=*/false);
    FusionModelParameters parameters;
    parameters.point_rule = FreeMarkingRule::plain();
    parameters.weight = weight;
    CHECK(integrate_snapshot_rays(map, rays, parameters) == 0);
    const bool per_cell = weight == SnapshotWeight::per_cell;
    CHECK(log_odds_at(map, 2.75) == Approx(per_cell ? l04 : 2 * l04).epsilon(1e-6));
    CHECK(log_odds_at(map, 5.25) == Approx(per_cell ? l08 : l08 + l04).epsilon(1e-6));
    CHECK(log_odds_at(map, 6.75) == Approx(l04).epsilon(1e-6));
    CHECK(log_odds_at(map, 8.25) == Approx(l08).epsilon(1e-6));
    // 17 cells: [0, 5) ten, [5, 5.5) one, [5.5, 8) five, [8, 8.5) one; per point the first eleven twice.
    CHECK(map.cell_updates() == (per_cell ? 17 : 28));
  }
}

TEST_CASE("per cell, repeating or reordering a snapshot's rays changes no cell", "[ALG-snapshot-cell-update][property]") {
  rc::prop("rays to a tilted plane, each repeated up to four times, shuffled", [] {
    const std::vector<PointRay> rays = *snapshot_rays();
    const std::vector<PointRay> laser = *snapshot_rays();
    std::vector<PointRay> repeated;
    for (const PointRay& r : rays) repeated.insert(repeated.end(), static_cast<std::size_t>(*rc::gen::inRange(1, 5)), r);
    const std::vector<std::size_t> order =
        *rc::gen::container<std::vector<std::size_t>>(repeated.size(), rc::gen::arbitrary<std::size_t>());
    std::vector<std::pair<std::size_t, std::size_t>> keyed;
    for (std::size_t k = 0; k < repeated.size(); ++k) keyed.emplace_back(order[k], k);
    std::sort(keyed.begin(), keyed.end());
    std::vector<PointRay> shuffled;
    for (const auto& [ignored, k] : keyed) shuffled.push_back(repeated[k]);
    RC_CLASSIFY(shuffled.size() > rays.size(), "some rays repeated");

    OccupancyMap once = map_seen_by_laser(laser), many = map_seen_by_laser(laser);
    integrate_snapshot_per_cell(once, rays, kRuleC);
    integrate_snapshot_per_cell(many, shuffled, kRuleC);
    RC_ASSERT(same_cells(once.tree(), many.tree()));
  });
}

TEST_CASE("per cell, a snapshot updates each cell at most once, and one ray per snapshot is the printed update",
          "[ALG-snapshot-cell-update][property]") {
  rc::prop("rays to a tilted plane after a few laser rays", [] {
    const std::vector<PointRay> rays = *snapshot_rays();
    const std::vector<PointRay> laser = *snapshot_rays();
    OccupancyMap map = map_seen_by_laser(laser);
    std::set<std::tuple<int, int, int>> cells;
    for (const PointRay& r : rays) {
      for (const CellUpdate& u : map.ray_updates(r.origin_o, r.end_o, r.model, kRuleC)) cells.emplace(u.key.x(), u.key.y(), u.key.z());
    }
    const long long before = map.cell_updates();
    integrate_snapshot_per_cell(map, rays, kRuleC);
    RC_ASSERT(map.cell_updates() - before == static_cast<long long>(cells.size()));

    OccupancyMap per_cell = map_seen_by_laser(laser), per_point = map_seen_by_laser(laser);
    integrate_snapshot_per_cell(per_cell, {rays.front()}, kRuleC);
    integrate_point_rays(per_point, {rays.front()}, kRuleC);
    RC_ASSERT(same_cells(per_cell.tree(), per_point.tree()));
  });
}

TEST_CASE("the updates a ray would write are the ones integrate_ray writes, under every rule", "[ALG-snapshot-cell-update][property]") {
  rc::prop("a ray into a map the laser has seen", [] {
    const std::vector<PointRay> laser = *snapshot_rays();
    const PointRay ray = (*snapshot_rays()).front();
    const int rule_index = *rc::gen::inRange(0, 3);
    const FreeMarkingRule rule = rule_index == 0   ? FreeMarkingRule::plain()
                                 : rule_index == 1 ? kRuleC
                                                   : FreeMarkingRule::approach_c_keeping_occupied(approach_c_preset(4));
    OccupancyMap written = map_seen_by_laser(laser), listed = map_seen_by_laser(laser);
    written.integrate_ray(ray.origin_o, ray.end_o, ray.model, rule);
    listed.integrate_updates(listed.ray_updates(ray.origin_o, ray.end_o, ray.model, rule));
    RC_ASSERT(same_cells(written.tree(), listed.tree()));
    RC_ASSERT(written.cell_updates() == listed.cell_updates());
  });
}
