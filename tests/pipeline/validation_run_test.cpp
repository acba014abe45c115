// The validation run of §4.6.2 (pipeline/validation_run.hpp) on the first 12 scans of the default
// scenario meadow: what it composes, checked against the definitions of its signals, not against its
// own earlier output (the chapter-4 goldens pin that, tests/cli/chapter4_goldens.sh).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <iterator>

#include "fovx/core/file_error.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/fusion/snapshot.hpp"
#include "fovx/map/octree_integration.hpp"
#include "fovx/pipeline/validation_run.hpp"
#include "fovx/sim/scenario.hpp"
#include "support/meadow12.hpp"

using namespace fovx;

namespace {

// The setup `fovx validate` makes, built here from the library's parts: the printed defaults, with the
// cell and approach given.
FusionRunInputs meadow_setup(double resolution_m) {
  FusionRunInputs s;
  dataset::DatasetReport report;
  s.data = dataset::read_dataset(test::meadow_12_directory(), report);
  REQUIRE(report.ok());
  s.navigation = navigation_history(s.data);
  s.scans = dataset_scan_rays(s.data, s.rays);
  s.resolution_m = resolution_m;
  s.laser = inverse_model_presets::laser_hit_p08();
  s.snapshot = snapshot_parameters_for(s.laser);
  s.model.step_rad = map_sampling_step_rad(resolution_m, s.data.manifest.laser.max_range_m);
  return s;
}

sim::Scene meadow_scene(const FusionRunInputs& s) { return sim::load_scene(s.data.truth->scene_file); }

const FusionRunInputs& setup_at_half_metre() {
  static const FusionRunInputs s = meadow_setup(0.5);
  return s;
}

const ValidationRun& run_at_half_metre() {
  static const ValidationRun run = validation_run(setup_at_half_metre(), meadow_scene(setup_at_half_metre()), ValidationParameters{});
  return run;
}

OccupiedCells set_union(const OccupiedCells& a, const OccupiedCells& b) {
  OccupiedCells u{a.resolution_m, {}};
  std::set_union(a.keys.begin(), a.keys.end(), b.keys.begin(), b.keys.end(), std::back_inserter(u.keys));
  return u;
}

bool includes(const OccupiedCells& outer, const OccupiedCells& inner) {
  return std::includes(outer.keys.begin(), outer.keys.end(), inner.keys.begin(), inner.keys.end());
}

}  // namespace

TEST_CASE("the laser-only map after the last scan is OT_T, and every row is a table over 8^h cells of the scans' signals",
          "[ALG-validation-trees][ALG-detection-curves][pipeline]") {
  const ValidationRun& run = run_at_half_metre();
  REQUIRE(run.rows.size() == setup_at_half_metre().scans.size());
  // The same scans in the same order into the same kind of map: OT_L,1:n is OT_T cell for cell.
  CHECK(run.increments.back().laser.keys == run.ot_t_cells.keys);
  CHECK(run.checks.at(0).passed);
  CHECK(run.ot_t_cells.keys == occupied_cells(*run.ot_t).keys);
  for (const DetectionRow& r : run.rows) {
    CHECK(r.t_l.n == (1LL << 36));  // 8^12
    CHECK(r.t_l.n_tr == run.ot_t_cells.count());
    CHECK(r.s_f.n_tr == run.ground.ot_s.count());
    CHECK(r.g_f->n_tr == run.ot_g.count());
  }
}

TEST_CASE("OT_S is OT_T with the plane's cells, OT_G the union of what laser and camera saw", "[ALG-validation-trees][pipeline]") {
  const ValidationRun& run = run_at_half_metre();
  CHECK(run.ground.ot_s.keys == set_union(run.ot_t_cells, run.ground.plane_cells).keys);
  CHECK(includes(run.ground.ot_s, run.ot_t_cells));
  CHECK(run.ot_g.keys == set_union(run.truth.laser, run.truth.camera).keys);
  CHECK_FALSE(run.truth.camera.keys.empty());
  // E_G is fitted to the meadow's ground hits: nearly horizontal.
  CHECK(std::abs(run.ground.fit.plane.normal.normalized().z()) > 0.99);
}

TEST_CASE("the missing laser cells are OT_T's cells the fused map does not hold occupied, with the fused map's state there",
          "[ALG-validation-trees][pipeline]") {
  const ValidationRun& run = run_at_half_metre();
  OccupiedCells expected{run.ot_t_cells.resolution_m, {}};
  std::set_difference(run.ot_t_cells.keys.begin(), run.ot_t_cells.keys.end(), run.ot_f_cells.keys.begin(), run.ot_f_cells.keys.end(),
                      std::back_inserter(expected.keys));
  REQUIRE(run.missing_laser_cells.size() == expected.keys.size());
  for (std::size_t k = 0; k < expected.keys.size(); ++k) {
    const MissingCell& m = run.missing_laser_cells[k];
    const octomap::OcTreeKey key = unpacked_key(expected.keys[k]);
    CHECK(run.ot_f->coordToKey(m.centre_o_m) == key);
    const octomap::OcTreeNode* node = run.ot_f->search(key);
    REQUIRE(m.fused_log_odds.has_value() == (node != nullptr));
    if (node) CHECK_FALSE(run.ot_f->isNodeOccupied(node));
  }
}

TEST_CASE("each object's hits and false alarms are its own true cells' table, the ground first", "[ALG-validation-trees][pipeline]") {
  const ValidationRun& run = run_at_half_metre();
  const sim::Scene scene = meadow_scene(setup_at_half_metre());
  REQUIRE(run.objects.size() == sim::object_bounds(scene).size() + 1);
  CHECK(run.objects.back().object == "away from every object");
  for (const ObjectOutcome& o : run.objects) {
    CHECK(o.laser_hits <= o.true_cells);
    CHECK(o.fused_hits <= o.true_cells);
  }
  // The ground's true cells are OT_G's cells in the ground's slab, and the laser's hits there are shared with OT_T.
  CHECK(run.objects.front().true_cells > 0);
  CHECK(run.objects.front().laser_hits > 0);
}

TEST_CASE("the run maps and validates at the setup's cell, the one the fusion samples with", "[ALG-validation-trees][pipeline]") {
  const FusionRunInputs setup = meadow_setup(1.0);
  const ValidationRun run = validation_run(setup, meadow_scene(setup), ValidationParameters{});
  CHECK(run.ot_t->getResolution() == 1.0);
  CHECK(run.ot_f->getResolution() == 1.0);
  for (const OccupiedCells* c : {&run.ot_t_cells, &run.ot_f_cells, &run.ground.ot_s, &run.ot_g}) CHECK(c->resolution_m == 1.0);
  // A coarser cell holds the same hits in fewer cells.
  CHECK(run.ot_t_cells.count() < run_at_half_metre().ot_t_cells.count());
}

TEST_CASE("a validation without truth, without a ground or with bad settings is refused by name",
          "[ALG-validation-trees][pipeline][bad-input]") {
  const FusionRunInputs& setup = setup_at_half_metre();
  const sim::Scene scene = meadow_scene(setup);
  CHECK_THROWS_MATCHES(require_validation_parameters(ValidationParameters{0, 12}), InvalidArgument,
                       Catch::Message("argument 'camera_step': must be at least 1"));
  CHECK_THROWS_MATCHES(require_validation_parameters(ValidationParameters{2, 17}), InvalidArgument,
                       Catch::Message("argument 'tree_height': must lie in [1, 16]"));
  CHECK_THROWS_AS(validation_run(setup, scene, ValidationParameters{2, 0}), InvalidArgument);
  FusionRunInputs no_truth = setup;
  no_truth.data.truth.reset();
  CHECK_THROWS_WITH(validation_run(no_truth, scene, ValidationParameters{}), Catch::Contains("has no truth/"));
  sim::Scene no_ground = scene;
  no_ground.grounds.clear();
  CHECK_THROWS_WITH(validation_run(setup, no_ground, ValidationParameters{}),
                    Catch::Contains("objects") && Catch::Contains("has no ground"));
}

TEST_CASE("a table without signal cells has no eq. 4.16, and a perfect one scores 1", "[ALG-detection-curves][pipeline]") {
  CHECK(std::isnan(table_measures(ContingencyTable{0, 3, 0, 100}).eq_4_16));
  CHECK(table_measures(ContingencyTable{10, 0, 10, 100}).eq_4_16 == 1.0);
}
