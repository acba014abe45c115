#include "fovx/pipeline/validation_run.hpp"

#include <algorithm>
#include <cmath>

#include "fovx/core/file_error.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/dataset/true_range_image.hpp"
#include "fovx/geometry/pose_extrapolation.hpp"
#include "fovx/pipeline/truth_points.hpp"
#include "fovx/validation/detection_measures.hpp"
#include "fovx/validation/validation_trees.hpp"

namespace fovx {
namespace {

// The maps of §4.6.2: OT_T from every scan, then OT_L,1:i and OT_F,1:i after every scan.
void map_and_fuse(const FusionRunInputs& setup, const StageProgress& progress, ValidationRun& run) {
  FreeMarkingMapper all_scans(setup.resolution_m, setup.approach, setup.laser);
  for (const ScanRays& scan : setup.scans) all_scans.add_scan(scan);
  run.ot_t = all_scans.map_at_resolution();

  FreeMarkingMapper laser_only(setup.resolution_m, setup.approach, setup.laser), fused(setup.resolution_m, setup.approach, setup.laser);
  const double t0_s = setup.data.scans.front().t_start_s;
  const auto n = static_cast<long long>(setup.scans.size());
  const auto after_scan = [&](const ScanRays& scan, const OccupancyMap& map) {
    laser_only.add_scan(scan);
    run.increments.push_back(IncrementCells{scan.scan, scan.t_end_s - t0_s, occupied_cells(laser_only.tree()), occupied_cells(map.tree())});
    if (progress) progress("scans mapped and fused", static_cast<long long>(run.increments.size()), n);
  };
  run.fusion =
      fuse_dataset_into_map(setup.inputs(), setup.setting(), checked_frame_images(setup.data), fused, FusionObservers{{}, after_scan});
  run.ot_f = fused.map_at_resolution();
}

const std::vector<sim::GroundPlane>& scene_grounds(const sim::Scene& scene, const dataset::Dataset& data) {
  if (scene.grounds.empty()) throw FileError(data.truth->scene_file, 0, "objects", "has no ground: there is no ground plane E_G to fit");
  return scene.grounds;
}

GroundSignal ground_signal(const FusionRunInputs& setup, const sim::Scene& scene, const ValidationRun& run) {
  const std::vector<Vec3> hits = ground_hits_o(setup.data, setup.scans, GroundSelection{scene_grounds(scene, setup.data)});
  GroundSignal g;
  g.fit = ground_plane_fit(hits, setup.rays.used);
  const CellColumns region = columns_union(known_columns(*run.ot_t), known_columns(*run.ot_f));
  g.plane_cells = ground_plane_cells(g.fit.plane, region, run.ot_t_cells.resolution_m);
  g.ot_s = union_of(run.ot_t_cells, g.plane_cells);
  return g;
}

TrueSurfaceCells true_surface_cells(const FusionRunInputs& setup, int camera_step_px, double resolution_m) {
  const dataset::Dataset& data = setup.data;
  TrueSurfaceCells cells{cells_of_points(laser_true_points_o(data, data.manifest.laser.max_range_m), resolution_m), {resolution_m, {}}};
  const PixelGrid grid = pixel_grid(data.manifest.camera);
  const TrueViewSampling sampling{camera_step_px, setup.snapshot.polygon.max_range_m};
  for (const dataset::ExposureTruth& e : data.truth->exposures) {
    if (e.frame < 0 || e.frame >= static_cast<int>(data.frames.size())) continue;
    const cv::Mat range_m = dataset::read_true_range_image(data.directory / dataset::true_range_image_path(e.frame),
                                                           data.manifest.camera.width_px, data.manifest.camera.height_px);
    const Mat4 T_o_from_c = transform_o_from_b(e.pose_b) * data.truth->T_b_from_c;
    cells.camera = union_of(cells.camera, cells_of_points(camera_true_points_o(grid, range_m, T_o_from_c, sampling), resolution_m));
  }
  return cells;
}

// The cells that touch a ground of the scene (its relief's slab).
OccupiedCells ground_cells_of(const sim::Scene& scene, const OccupiedCells& cells) {
  const std::vector<sim::ObjectBounds> bounds = sim::object_bounds(scene);
  OccupiedCells ground{cells.resolution_m, {}};
  for (std::size_t k = 0; k < scene.grounds.size(); ++k)
    ground = union_of(ground, cells_in_box(cells, bounds[k].min_o_m, bounds[k].max_o_m));
  return ground;
}

CeilingOutcome ceiling_outcome(const sim::Scene& scene, const ValidationRun& run) {
  const CeilingSignals signals{run.ot_t_cells, run.ground.ot_s, run.truth.camera,
                               difference_of(run.truth.camera, ground_cells_of(scene, run.truth.camera)), run.truth.laser};
  return CeilingOutcome{extension_ceiling(signals), share_of_ceiling(signals, run.ot_f_cells),
                        printed_d_prime_s_f(run.end()) / hit_rate_minus_false_alarm_rate(run.end().t_f)};
}

bool holds(const OccupiedCells& s, std::uint64_t k) { return std::binary_search(s.keys.begin(), s.keys.end(), k); }

std::vector<MissingCell> missing_laser_cells(const ValidationRun& run) {
  std::vector<MissingCell> missing;
  for (const std::uint64_t k : run.ot_t_cells.keys) {
    if (holds(run.ot_f_cells, k)) continue;
    const octomap::OcTreeKey key = unpacked_key(k);
    const octomap::OcTreeNode* node = run.ot_f->search(key);
    missing.push_back(MissingCell{run.ot_f->keyToCoord(key), node ? std::optional<float>(node->getLogOdds()) : std::nullopt,
                                  holds(run.ground.plane_cells, k), holds(run.ot_g, k)});
  }
  return missing;
}

// Per object of the scene: where the extension helps and where it fails (fine structures, overhangs).
// The cells touching a ground count for the ground only.
std::vector<ObjectOutcome> object_outcomes(const sim::Scene& scene, const ValidationRun& run) {
  const OccupiedCells &ot_g = run.ot_g, &ot_t = run.ot_t_cells, &ot_f = run.ot_f_cells;
  const long long n = run.end().t_l.n;
  const std::vector<sim::ObjectBounds> bounds = sim::object_bounds(scene);
  const auto ground_of = [&](const OccupiedCells& cells) { return ground_cells_of(scene, cells); };
  const OccupiedCells g_above = difference_of(ot_g, ground_of(ot_g)), t_above = difference_of(ot_t, ground_of(ot_t)),
                      f_above = difference_of(ot_f, ground_of(ot_f));
  std::vector<ObjectOutcome> objects;
  OccupiedCells near_t{ot_t.resolution_m, {}}, near_f = near_t, near_g = near_t;
  const auto add_row = [&](const std::string& name, const OccupiedCells& truth, const OccupiedCells& t, const OccupiedCells& f) {
    const ContingencyTable laser = contingency_table(t, truth, n), fused = contingency_table(f, truth, n);
    objects.push_back(ObjectOutcome{name, truth.count(), laser.n_hi, fused.n_hi, laser.n_fa, fused.n_fa});
  };
  for (std::size_t k = 0; k < bounds.size(); ++k) {
    const sim::ObjectBounds& b = bounds[k];
    const bool ground = k < scene.grounds.size();
    const auto inside = [&](const OccupiedCells& all, const OccupiedCells& above) {
      return cells_in_box(ground ? all : above, b.min_o_m, b.max_o_m);
    };
    const OccupiedCells truth = inside(ot_g, g_above), t = inside(ot_t, t_above), f = inside(ot_f, f_above);
    add_row(b.name, truth, t, f);
    near_g = union_of(near_g, truth);
    near_t = union_of(near_t, t);
    near_f = union_of(near_f, f);
  }
  add_row("away from every object", difference_of(ot_g, near_g), difference_of(ot_t, near_t), difference_of(ot_f, near_f));
  return objects;
}

std::vector<ValidationCheck> checks_of(const ValidationRun& run) {
  const DetectionRow& end = run.end();
  const OccupiedCells& last_laser = run.increments.back().laser;
  const double s_f = table_measures(end.s_f).eq_4_16, t_f = table_measures(end.t_f).eq_4_16;
  const double printed = printed_d_prime_s_f(end);
  return {{"OT_L,1:n equals OT_T cell for cell", last_laser.keys == run.ot_t_cells.keys,
           std::to_string(last_laser.count()) + " and " + std::to_string(run.ot_t_cells.count()) + " occupied cells, " +
               std::to_string(end.t_l.n_hi) + " shared"},
          {"n_Hi of OT_F reaches n_Tr (every laser obstacle in the fused map)", end.t_f.n_hi == end.t_f.n_tr,
           std::to_string(end.t_f.n_hi) + " of " + std::to_string(end.t_f.n_tr) + " (missing_laser_cells.csv explains the rest)", false},
          {"d'_S,F > d'_T,F at the end (d'_S,F as printed, over n_T)", printed > t_f,
           std::to_string(printed) + " against " + std::to_string(t_f)},
          {"the hit rate on OT_S exceeds d'_T,F at the end (bounded by the plane's share, ERR-4.21)", s_f > t_f,
           std::to_string(s_f) + " against " + std::to_string(t_f), false}};
}

}  // namespace

TableMeasures table_measures(const ContingencyTable& t) {
  return TableMeasures{t.n_tr > 0 ? hit_rate_minus_false_alarm_rate(t) : std::nan(""), sensitivity_index(t)};
}

void require_validation_parameters(const ValidationParameters& parameters) {
  if (parameters.camera_step_px < 1) throw InvalidArgument("camera_step", "must be at least 1");
  if (parameters.tree_height < 1 || parameters.tree_height > 16) throw InvalidArgument("tree_height", "must lie in [1, 16]");
}

const dataset::Truth& required_truth(const dataset::Dataset& data) {
  if (!data.truth) throw FileError(data.directory, 0, "", "has no truth/: validation needs the simulator's ground truth");
  return *data.truth;
}

ValidationRun validation_run(const FusionRunInputs& setup, const sim::Scene& scene, const ValidationParameters& settings,
                             const StageProgress& progress) {
  require_validation_parameters(settings);
  required_truth(setup.data);
  ValidationRun run;
  map_and_fuse(setup, progress, run);
  run.ot_t_cells = occupied_cells(*run.ot_t);
  run.ot_f_cells = occupied_cells(*run.ot_f);
  run.ground = ground_signal(setup, scene, run);
  run.truth = true_surface_cells(setup, settings.camera_step_px, run.ot_t_cells.resolution_m);
  run.ot_g = run.truth.ot_g();
  run.rows = detection_curves(run.increments, ValidationSignals{run.ot_t_cells, run.ground.ot_s, run.ot_g}, settings.tree_height);
  run.checks = checks_of(run);
  run.ceiling = ceiling_outcome(scene, run);
  run.objects = object_outcomes(scene, run);
  run.missing_laser_cells = missing_laser_cells(run);
  return run;
}

}  // namespace fovx
