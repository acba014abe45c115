// spec: ALG-ray-update, ALG-octree-integration
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <octomap/OcTree.h>
#include <map>
#include <memory>
#include <sstream>

#include "fovx/io/stderr_silenced.hpp"
#include "fovx/map/occupancy.hpp"
#include "fovx/map/octree_integration.hpp"
#include "fovx/map/octree_path.hpp"
#include "fovx/map/ray_update.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;
using fovx::test::rejected_argument;
using fovx::test::uniform;

namespace {

const InverseSensorModel kHit = inverse_model_presets::laser_hit_p08();

rc::Gen<Vec3> point_in_box(double half_size_m) { return fovx::test::vec3_in(-half_size_m, half_size_m); }

std::array<int, 3> as_array(const CellIndex& k) { return {k.x(), k.y(), k.z()}; }

// The OctoMap key of three cell keys drawn as int inside [0, 65535].
octomap::OcTreeKey key_at(int x, int y, int z) {
  return octomap::OcTreeKey(static_cast<octomap::key_type>(x), static_cast<octomap::key_type>(y), static_cast<octomap::key_type>(z));
}

}  // namespace

TEST_CASE("the updates of one ray by hand", "[ALG-ray-update][analytic]") {
  const auto updates = ray_update(Vec3(0.05, 0.05, 0.05), Vec3(0.35, 0.05, 0.05), 0.1, kHit);
  REQUIRE(updates.size() == 4);
  // Chord midpoints: [0, 0.05] → 0.025, [0.05, 0.15] → 0.1, [0.15, 0.25] → 0.2; the end cell at Z_p = 0.3.
  CHECK(updates[0].z_m == Approx(0.025).epsilon(1e-12));
  CHECK(updates[2].z_m == Approx(0.2).epsilon(1e-12));
  CHECK(updates[3].z_m == Approx(0.3).epsilon(1e-12));
  CHECK(updates[3].p == Approx(0.8).epsilon(1e-12));
  // 0.1 m = 3.33 σ before the hit: p = p_free·(1 − g) + 0.8·g with g = e^(−(0.1/0.03)²/2).
  const double g = std::exp(-0.5 * (0.1 / 0.03) * (0.1 / 0.03));
  CHECK(updates[2].p == Approx(0.4 * (1 - g) + 0.8 * g).epsilon(1e-12));
  CHECK(updates[0].p == Approx(0.4).epsilon(1e-12));
}

TEST_CASE("a reading beyond the range frees the ray up to Z_max and marks nothing", "[ALG-ray-update][analytic]") {
  InverseSensorModel model = kHit;
  model.z_max_m = 1.0;
  const auto updates = ray_update(Vec3(0.05, 0.05, 0.05), Vec3(3.05, 0.05, 0.05), 0.1, model);
  REQUIRE(updates.size() == 10);  // cells 0 … 9 up to 1.05 m; the cell at Z_max itself gets nothing
  for (const CellUpdate& u : updates) CHECK(u.p == model.p_free);
  CHECK(rejected_argument([] { ray_update(Vec3::Zero(), Vec3(1, 0, 0), 0.1, inverse_model_presets::laser_admissible_limit()); }) == "eta");
  CHECK(rejected_argument([] { ray_update(Vec3(NAN, 0, 0), Vec3(1, 0, 0), 0.1, kHit); }) == "origin");
}

TEST_CASE("every update is a finite probability on the ray's cells, free before the hit and occupied at it", "[ALG-ray-update][property]") {
  rc::prop("cells = ray_cells(+ end); 0 < p < 1; z increasing and ≤ Z_p; p(end) is the peak; earlier cells ≤ p_unknown", [] {
    const Vec3 origin = *point_in_box(5), end = *point_in_box(5);
    const double res = *rc::gen::element(0.1, 0.2, 0.5);
    const auto updates = ray_update(origin, end, res, kHit);
    const RayCells cells = ray_cells(origin, end, res);
    const double z_p = (end - origin).norm();
    RC_ASSERT(updates.size() == cells.traversed.size() + 1);
    for (std::size_t i = 0; i < updates.size(); ++i) {
      RC_ASSERT(std::isfinite(updates[i].p));
      RC_ASSERT(updates[i].p > 0.0);
      RC_ASSERT(updates[i].p < 1.0);
      RC_ASSERT(updates[i].z_m <= z_p + 1e-9);
      if (i > 0) RC_ASSERT(updates[i].z_m >= updates[i - 1].z_m - 1e-9);
      if (i + 1 < updates.size()) {
        RC_ASSERT(updates[i].key == cells.traversed[i]);
        RC_ASSERT(updates[i].p <= *inverse_sensor_probability(kHit, z_p, z_p));
      }
    }
    RC_ASSERT(updates.back().key == cells.end);
    RC_ASSERT(std::abs(updates.back().p - 0.8) < 1e-12);
  });
}

TEST_CASE("two hits on one cell add their log-odds in the OcTree", "[ALG-octree-integration][analytic]") {
  octomap::OcTree tree(0.1);
  configure_clamping(tree, false);
  const auto updates = ray_update(Vec3(0.05, 0.05, 0.05), Vec3(0.35, 0.05, 0.05), 0.1, kHit);
  integrate_updates(tree, updates);
  integrate_updates(tree, updates);
  const octomap::OcTreeNode* hit = tree.search(octomap::point3d(0.35f, 0.05f, 0.05f));
  REQUIRE(hit != nullptr);
  CHECK(hit->getLogOdds() == Approx(2 * std::log(4.0)).epsilon(1e-6));  // 2·logit(0.8)
  const octomap::OcTreeNode* free = tree.search(octomap::point3d(0.05f, 0.05f, 0.05f));
  CHECK(free->getLogOdds() == Approx(2 * std::log(0.4 / 0.6)).epsilon(1e-6));
  // With OctoMap's clamping, three hits stop at its upper threshold 0.971.
  octomap::OcTree clamped(0.1);
  configure_clamping(clamped, true);
  for (int i = 0; i < 3; ++i) integrate_updates(clamped, updates);
  CHECK(clamped.search(octomap::point3d(0.35f, 0.05f, 0.05f))->getOccupancy() == Approx(0.971).epsilon(1e-4));
}

TEST_CASE("without clamping the OcTree holds exactly the Bayes sums of the pure updates", "[ALG-octree-integration][property]") {
  rc::prop("leaf log-odds = Σ logit(p) per key (eq. 2.61, prior 0.5); every value finite", [] {
    const double res = *rc::gen::element(0.1, 0.25);
    octomap::OcTree tree(res);
    configure_clamping(tree, false);
    std::map<std::array<int, 3>, double> expected;
    const int rays = *rc::gen::inRange(1, 12);
    const Vec3 origin = *point_in_box(1);
    for (int r = 0; r < rays; ++r) {
      const auto updates = ray_update(origin, *point_in_box(4), res, kHit);
      integrate_updates(tree, updates);
      for (const CellUpdate& u : updates) expected[as_array(u.key)] += log_odds(u.p);
    }
    // Looked up by key: OctoMap may prune eight equal siblings into their parent.
    for (const auto& [k, l] : expected) {
      const octomap::OcTreeNode* node = tree.search(octomap::OcTreeKey(
          static_cast<octomap::key_type>(k[0]), static_cast<octomap::key_type>(k[1]), static_cast<octomap::key_type>(k[2])));
      RC_ASSERT(node != nullptr);
      RC_ASSERT(std::abs(node->getLogOdds() - l) < 1e-4);
    }
    for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) RC_ASSERT(std::isfinite(it->getLogOdds()));
    RC_ASSERT(tree.getNumLeafNodes() <= expected.size());
  });
}

TEST_CASE("one descent updates a leaf as OctoMap's lazy updateNode does, node for node", "[ALG-octree-integration][property]") {
  rc::prop("random updates in a few cells, blocks filled, the trees settled and pruned between them", [] {
    octomap::OcTree ours(0.5), octomaps(0.5);  // OctoMap's search and recursive descent: the oracle
    const bool clamping = *rc::gen::arbitrary<bool>();
    configure_clamping(ours, clamping);
    configure_clamping(octomaps, clamping);
    auto lazy = std::make_unique<LazyLeafUpdates>(ours);
    const auto update_both = [&](const octomap::OcTreeKey& key, float u) {
      const octomap::OcTreeNode* ours_node = lazy->updated_leaf(key, u);
      const octomap::OcTreeNode* octomaps_node = octomaps.updateNode(key, u, true);
      RC_ASSERT(ours_node->getLogOdds() == octomaps_node->getLogOdds());
      RC_ASSERT(ours.size() == octomaps.size());
    };
    // Four cells a side around the tree's centre, two octants of the leaves' parents: updates meet and clamp.
    const auto coordinate = rc::gen::inRange<int>(32766, 32770);
    const auto update = rc::gen::element(0.0F, 0.85F, -0.4F, 2.5F, -2.5F);
    const int steps = *rc::gen::inRange(1, 300);
    for (int k = 0; k < steps; ++k) {
      const int step = *rc::gen::inRange(0, 20);
      if (step == 0) {
        settle_inner_nodes(ours);
        settle_inner_nodes(octomaps);
        lazy = std::make_unique<LazyLeafUpdates>(ours);  // the pruning deleted nodes of its path
      } else if (step == 1) {
        // A parent's eight leaves twice the same update: with clamping they become equal and prune when settled.
        const auto base = [] { return 32766 + 2 * *rc::gen::inRange(0, 2); };
        const int x = base(), y = base(), z = base();
        const float u = *update;
        for (int twice = 0; twice < 2; ++twice) {
          for (int child = 0; child < 8; ++child) update_both(key_at(x + (child & 1), y + (child >> 1 & 1), z + (child >> 2)), u);
        }
      } else {
        update_both(key_at(*coordinate, *coordinate, *coordinate), *update);
      }
    }
    std::ostringstream ours_ot, octomaps_ot;
    {
      const StderrSilenced quiet;  // OctoMap reports " done." for every tree it writes
      ours.write(ours_ot);
      octomaps.write(octomaps_ot);
    }
    RC_ASSERT(ours_ot.str() == octomaps_ot.str());
  });
}

TEST_CASE("updates handed the leaves a search found before them leave the tree node for node as OctoMap's lazy updates",
          "[ALG-octree-integration][property]") {
  rc::prop("batches of random updates in a few cells, the trees settled between batches", [] {
    octomap::OcTree hinted(0.5), octomaps(0.5);  // OctoMap's lazy updateNode: the oracle
    const bool clamping = *rc::gen::arbitrary<bool>();
    configure_clamping(hinted, clamping);
    configure_clamping(octomaps, clamping);
    IntegrationOptions lazy;
    lazy.lazy_inner_nodes = true;
    const auto coordinate = rc::gen::inRange<int>(32766, 32770);
    const auto probability = rc::gen::element(0.5, 0.6, 0.4, 0.97, 0.03);
    const int batches = *rc::gen::inRange(1, 12);
    for (int b = 0; b < batches; ++b) {
      std::vector<CellUpdate> updates;
      const int count = *rc::gen::inRange(1, 60);
      for (int k = 0; k < count; ++k) updates.push_back({CellIndex(*coordinate, *coordinate, *coordinate), 0.0, *probability});
      // The leaves before the batch, as approach C's read of the ray finds them; a key repeats at times.
      OctreePath path(hinted);
      std::vector<octomap::OcTreeNode*> leaves;
      for (const CellUpdate& u : updates) {
        octomap::OcTreeNode* found = path.search(octree_key(u.key));
        leaves.push_back(path.end_depth() == OctreePath::kLeafDepth ? found : nullptr);
      }
      integrate_updates(hinted, updates, lazy, leaves);
      for (const CellUpdate& u : updates) octomaps.updateNode(octree_key(u.key), static_cast<float>(log_odds(u.p)), true);
      RC_ASSERT(hinted.size() == octomaps.size());
      if (*rc::gen::inRange(0, 3) == 0) {
        settle_inner_nodes(hinted);
        settle_inner_nodes(octomaps);
      }
    }
    std::ostringstream hinted_ot, octomaps_ot;
    {
      const StderrSilenced quiet;  // OctoMap reports " done." for every tree it writes
      hinted.write(hinted_ot);
      octomaps.write(octomaps_ot);
    }
    RC_ASSERT(hinted_ot.str() == octomaps_ot.str());
  });
  octomap::OcTree tree(0.5);
  const std::vector<CellUpdate> one{{CellIndex(32768, 32768, 32768), 0.0, 0.7}};
  CHECK(rejected_argument([&] { integrate_updates(tree, one, IntegrationOptions{}, {nullptr}); }) == "known_leaves");
  IntegrationOptions lazy;
  lazy.lazy_inner_nodes = true;
  CHECK(rejected_argument([&] { integrate_updates(tree, one, lazy, {nullptr, nullptr}); }) == "known_leaves");
}
