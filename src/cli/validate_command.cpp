#include "cli/validate_command.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "cli/fusion_setup.hpp"
#include "cli/map_outputs.hpp"
#include "cli/output_files.hpp"
#include "cli/progress_report.hpp"
#include "core/file_error.hpp"
#include "core/invalid_argument.hpp"
#include "core/result_directory.hpp"
#include "dataset/true_range_image.hpp"
#include "geometry/pose_extrapolation.hpp"
#include "map/occupancy.hpp"
#include "report/line_chart.hpp"
#include "sim/scenario.hpp"
#include "validation/detection_curves.hpp"
#include "validation/detection_measures.hpp"
#include "validation/extension_ceiling.hpp"
#include "validation/ground_plane.hpp"
#include "validation/validation_trees.hpp"

namespace fovx::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The maps of §4.6.2: OT_T from every scan, then OT_L,1:i and OT_F,1:i after every scan.
struct ValidationMaps {
  std::unique_ptr<octomap::OcTree> ot_t, ot_f;
  std::vector<IncrementCells> increments;
  FusedMapStatistics fusion;
};

ValidationMaps validation_maps(const FusionSetup& setup, ProgressReport& progress) {
  const double resolution_m = 0.5;
  const ApproachConfig c4 = approach_preset("C4");
  ValidationMaps maps;
  FreeMarkingMapper all_scans(resolution_m, c4, setup.laser);
  for (const ScanRays& scan : setup.scans) all_scans.add_scan(scan);
  maps.ot_t = all_scans.map_at_resolution();

  FreeMarkingMapper laser_only(resolution_m, c4, setup.laser), fused(resolution_m, c4, setup.laser);
  const double t0_s = setup.data.scans.front().t_start_s;
  const auto n = setup.scans.size();
  const auto after_scan = [&](const ScanRays& scan, const OccupancyMap& map) {
    laser_only.add_scan(scan);
    maps.increments.push_back(IncrementCells{scan.scan, scan.t_end_s - t0_s, occupied_cells(laser_only.tree()), occupied_cells(map.tree())});
    progress("scans mapped and fused", static_cast<long long>(maps.increments.size()), static_cast<long long>(n));
  };
  maps.fusion = fuse_dataset_into_map(setup.inputs(), setup.setting(), checked_frame_images(setup.data), fused, FusionObservers{{}, after_scan});
  maps.ot_f = fused.map_at_resolution();
  return maps;
}

const std::vector<sim::GroundPlane>& scene_grounds(const sim::Scene& scene, const dataset::Dataset& data) {
  if (scene.grounds.empty()) throw FileError(data.truth->scene_file, 0, "objects", "has no ground: there is no ground plane E_G to fit");
  return scene.grounds;
}

// OT_T's hits on the ground, E_G through them, and OT_S: OT_T and the plane's cells over the columns
// both maps know (ERR-4.17).
struct GroundSignal {
  GroundPlaneFit fit;
  OccupiedCells plane_cells;
  OccupiedCells ot_s;
};

GroundSignal ground_signal(const FusionSetup& setup, const sim::Scene& scene, const ValidationMaps& maps, const OccupiedCells& ot_t) {
  const std::vector<Vec3> hits = ground_hits_o(setup.data, setup.scans, GroundSelection{scene_grounds(scene, setup.data)});
  GroundSignal g;
  g.fit = ground_plane_fit(hits, setup.rays.used);
  const CellColumns region = columns_union(known_columns(*maps.ot_t), known_columns(*maps.ot_f));
  g.plane_cells = ground_plane_cells(g.fit.plane, region, ot_t.resolution_m);
  g.ot_s = union_of(ot_t, g.plane_cells);
  return g;
}

// The cells of the true surfaces each sensor saw, out to its maximum range; OT_G is their union.
struct TrueSurfaceCells {
  OccupiedCells laser, camera;
  OccupiedCells ot_g() const { return union_of(laser, camera); }
};

TrueSurfaceCells true_surface_cells(const FusionSetup& setup, int camera_step_px, double resolution_m) {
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
  for (std::size_t k = 0; k < scene.grounds.size(); ++k) ground = union_of(ground, cells_in_box(cells, bounds[k].min_o_m, bounds[k].max_o_m));
  return ground;
}

CeilingSignals ceiling_signals(const sim::Scene& scene, const OccupiedCells& ot_t, const GroundSignal& ground, const TrueSurfaceCells& truth) {
  return CeilingSignals{ot_t, ground.ot_s, truth.camera, difference_of(truth.camera, ground_cells_of(scene, truth.camera)), truth.laser};
}

json ceiling_json(const CeilingSignals& signals, const OccupiedCells& ot_f, const DetectionRow& end) {
  const ExtensionCeiling c = extension_ceiling(signals);
  const double share = share_of_ceiling(signals, ot_f);
  const double ratio = printed_d_prime_s_f(end) / hit_rate_minus_false_alarm_rate(end.t_f);
  return json{{"plane_beyond_ot_t", c.plane_beyond_ot_t},
              {"seen_plane", c.seen_plane},
              {"camera_only_obstacles", c.camera_only_obstacles},
              {"attainable_d_s_f_printed", c.attainable_d_s_f_printed},
              {"attainable_ratio", c.attainable_d_s_f_printed},
              {"achieved_ratio", ratio},
              {"share_of_ceiling", std::isnan(share) ? json(nullptr) : json(share)}};
}

struct Measures {
  double eq_4_16 = 0.0;
  double d_prime = 0.0;
};

Measures measures_of(const ContingencyTable& t) {
  return Measures{t.n_tr > 0 ? hit_rate_minus_false_alarm_rate(t) : std::nan(""), sensitivity_index(t)};
}

void write_table_columns(std::ostream& csv, const ContingencyTable& t) {
  const Measures m = measures_of(t);
  csv << "," << t.n_occ() << "," << t.n_hi << "," << t.n_fa << "," << t.n_tr << "," << m.eq_4_16 << "," << m.d_prime;
}

void write_curves_csv(const fs::path& file, const std::vector<DetectionRow>& rows) {
  std::ofstream csv(file);
  csv << std::setprecision(10) << "scan,t_s,n";
  for (const char* p : {"t_l", "t_f", "s_f", "g_l", "g_f"}) {
    for (const char* c : {"n_occ", "n_hi", "n_fa", "n_tr", "eq_4_16", "d_prime"}) csv << "," << p << "_" << c;
  }
  csv << ",n_pl,d_s_f_printed\n";
  for (const DetectionRow& r : rows) {
    csv << r.scan << "," << r.t_s << "," << r.t_l.n;
    for (const ContingencyTable* t : {&r.t_l, &r.t_f, &r.s_f}) write_table_columns(csv, *t);
    for (const auto* t : {&r.g_l, &r.g_f}) write_table_columns(csv, **t);
    csv << "," << r.n_pl() << "," << printed_d_prime_s_f(r) << "\n";
  }
  close_checked(csv, file);
}

template <class F>
std::vector<double> column(const std::vector<DetectionRow>& rows, F value) {
  std::vector<double> values;
  for (const DetectionRow& r : rows) values.push_back(static_cast<double>(value(r)));
  return values;
}

const cv::Scalar kBlue(180, 90, 20), kOrange(20, 130, 240), kGreen(60, 160, 40), kRed(40, 40, 210), kGrey(120, 120, 120),
    kPurple(160, 70, 140), kBrown(40, 90, 140);

report::LineChart chart(const std::string& title, const std::vector<DetectionRow>& rows, const std::string& y_label) {
  return report::LineChart{title, "time since the first scan [s]", y_label, column(rows, [](const DetectionRow& r) { return r.t_s; }), {}};
}

struct FigureFiles {
  std::vector<std::pair<std::string, fs::path>> files;  ///< caption, file
};

void add_figure(FigureFiles& figures, const fs::path& file, const std::string& caption, const report::LineChart& c) {
  write_png(file, report::line_chart_image(c));
  figures.files.emplace_back(caption, file);
}

// The ceiling drawn as a level line beside the curves it bounds.
struct CeilingLines {
  double seen_plane = 0.0;
  double attainable_d_s_f = 0.0;
};

FigureFiles write_figures(const fs::path& dir, const std::vector<DetectionRow>& rows, const CeilingLines& ceiling) {
  const std::vector<double> level_seen(rows.size(), ceiling.seen_plane), level_d(rows.size(), ceiling.attainable_d_s_f);
  FigureFiles figures;
  auto c36 = chart("Fig. 4.36: OT_L,1:i against OT_T (laser only)", rows, "cells");
  c36.series = {{"n_Tr (OT_T)", kGrey, column(rows, [](const DetectionRow& r) { return r.t_l.n_tr; })},
                {"n_Occ", kBlue, column(rows, [](const DetectionRow& r) { return r.t_l.n_occ(); })},
                {"n_Hi", kGreen, column(rows, [](const DetectionRow& r) { return r.t_l.n_hi; })},
                {"n_Fa", kRed, column(rows, [](const DetectionRow& r) { return r.t_l.n_fa; })}};
  add_figure(figures, dir / "fig_4_36.png", "Fig. 4.36: the laser-only map after each scan against OT_T", c36);
  auto c37 = chart("Fig. 4.37: OT_F,1:i against OT_S (fused)", rows, "cells");
  c37.series = {{"n_T (OT_T)", kGrey, column(rows, [](const DetectionRow& r) { return r.t_f.n_tr; })},
                {"n_S (OT_S)", kBrown, column(rows, [](const DetectionRow& r) { return r.s_f.n_tr; })},
                {"n_Occ", kBlue, column(rows, [](const DetectionRow& r) { return r.s_f.n_occ(); })},
                {"n_Hi", kGreen, column(rows, [](const DetectionRow& r) { return r.t_f.n_hi; })},
                {"n_Pl", kPurple, column(rows, [](const DetectionRow& r) { return r.n_pl(); })},
                {"n_Pl attainable", kOrange, level_seen},
                {"n_Fa", kRed, column(rows, [](const DetectionRow& r) { return r.s_f.n_fa; })}};
  add_figure(figures, dir / "fig_4_37.png", "Fig. 4.37: the fused map after each scan against OT_S", c37);
  auto c38 = chart("Fig. 4.38: detection performance, eq. 4.16", rows, "eq. 4.16");
  c38.series = {{"d'_T,L", kGrey, column(rows, [](const DetectionRow& r) { return measures_of(r.t_l).eq_4_16; })},
                {"d'_T,F", kBlue, column(rows, [](const DetectionRow& r) { return measures_of(r.t_f).eq_4_16; })},
                {"d'_S,F (as printed)", kGreen, column(rows, printed_d_prime_s_f)},
                {"d'_S,F attainable (ceiling)", kPurple, level_d},
                {"d'_S,F (rate on OT_S)", kOrange, column(rows, [](const DetectionRow& r) { return measures_of(r.s_f).eq_4_16; })}};
  add_figure(figures, dir / "fig_4_38.png",
             "Fig. 4.38: eq. 4.16 of both maps; d'_S,F as printed divides by n_T, the rate on OT_S by n_S (ERR-4.21)", c38);
  auto sdt = chart("Fig. 4.38 with signal detection's d' = z(H) - z(F)", rows, "d'");
  sdt.series = {{"d'_T,L", kGrey, column(rows, [](const DetectionRow& r) { return measures_of(r.t_l).d_prime; })},
                {"d'_T,F", kBlue, column(rows, [](const DetectionRow& r) { return measures_of(r.t_f).d_prime; })},
                {"d'_S,F", kGreen, column(rows, [](const DetectionRow& r) { return measures_of(r.s_f).d_prime; })}};
  add_figure(figures, dir / "fig_4_38_sensitivity.png", "Fig. 4.38 with the sensitivity index d' (ERR-4.12)", sdt);
  auto g = chart("Against the true surfaces OT_G (beyond the dissertation)", rows, "cells");
  g.series = {{"n_G (OT_G)", kGrey, column(rows, [](const DetectionRow& r) { return r.g_f->n_tr; })},
              {"n_Occ fused", kBlue, column(rows, [](const DetectionRow& r) { return r.g_f->n_occ(); })},
              {"n_Hi fused", kGreen, column(rows, [](const DetectionRow& r) { return r.g_f->n_hi; })},
              {"n_Occ laser", kOrange, column(rows, [](const DetectionRow& r) { return r.g_l->n_occ(); })},
              {"n_Hi laser", kBrown, column(rows, [](const DetectionRow& r) { return r.g_l->n_hi; })}};
  add_figure(figures, dir / "fig_truth.png", "Both maps after each scan against the true surfaces the sensors saw (OT_G)", g);
  return figures;
}

json table_json(const ContingencyTable& t) {
  const Measures m = measures_of(t);
  return json{{"n_occ", t.n_occ()}, {"n_hi", t.n_hi}, {"n_fa", t.n_fa}, {"n_tr", t.n_tr}, {"n", t.n},
              {"eq_4_16", m.eq_4_16}, {"d_prime", m.d_prime}};
}

json fit_json(const GroundPlaneFit& f) {
  return json{{"centroid_o_m", {f.plane.centroid.x(), f.plane.centroid.y(), f.plane.centroid.z()}},
              {"normal_o", {f.plane.normal.x(), f.plane.normal.y(), f.plane.normal.z()}},
              {"ground_hits", f.count}, {"share_of_hits", f.share}, {"max_m", f.max_m}, {"median_m", f.median_m},
              {"upper_quartile_m", f.upper_quartile_m}};
}

// The cells OT_T holds occupied and the final OT_F does not, each with what the fused map holds there and
// whether it lies on E_G or a true surface: the explanation the check n_Hi = n_Tr asks for.
json missing_cells(const fs::path& file, const ValidationMaps& maps, const OccupiedCells& ot_t, const OccupiedCells& fused,
                   const GroundSignal& ground, const OccupiedCells& ot_g) {
  std::ofstream csv(file);
  csv << std::setprecision(10) << "north_m,east_m,down_m,fused_state,fused_log_odds,on_ground_plane,on_true_surface\n";
  long long free_cells = 0, unknown = 0, on_plane = 0, on_truth = 0, count = 0;
  const auto contains = [](const OccupiedCells& s, std::uint64_t k) { return std::binary_search(s.keys.begin(), s.keys.end(), k); };
  for (const std::uint64_t k : ot_t.keys) {
    if (contains(fused, k)) continue;
    ++count;
    const octomap::OcTreeKey key = unpacked_key(k);
    const octomap::point3d c = maps.ot_f->keyToCoord(key);
    const octomap::OcTreeNode* node = maps.ot_f->search(key);
    const bool plane = contains(ground.plane_cells, k), truth = contains(ot_g, k);
    (node ? free_cells : unknown) += 1;
    on_plane += plane;
    on_truth += truth;
    csv << c.x() << "," << c.y() << "," << c.z() << "," << (node ? "free" : "unknown") << ",";
    if (node) csv << node->getLogOdds();
    csv << "," << plane << "," << truth << "\n";
  }
  close_checked(csv, file);
  return json{{"cells", count}, {"free_in_fused", free_cells}, {"unknown_in_fused", unknown}, {"on_ground_plane", on_plane},
              {"on_true_surface", on_truth}, {"file", file.filename().string()}};
}

// Per object of the scene: its true cells and what each map found of them, where the extension helps
// and where it fails (fine structures, overhangs). The cells touching a ground count for the ground only.
json objects_json(const sim::Scene& scene, const OccupiedCells& ot_g, const OccupiedCells& ot_t, const OccupiedCells& ot_f, long long n) {
  const std::vector<sim::ObjectBounds> bounds = sim::object_bounds(scene);
  const auto ground_of = [&](const OccupiedCells& cells) { return ground_cells_of(scene, cells); };
  const OccupiedCells g_above = difference_of(ot_g, ground_of(ot_g)), t_above = difference_of(ot_t, ground_of(ot_t)),
                      f_above = difference_of(ot_f, ground_of(ot_f));
  json objects = json::array();
  OccupiedCells near_t{ot_t.resolution_m, {}}, near_f = near_t, near_g = near_t;
  const auto add_row = [&](const std::string& name, const OccupiedCells& truth, const OccupiedCells& t, const OccupiedCells& f) {
    const ContingencyTable laser = contingency_table(t, truth, n), fused = contingency_table(f, truth, n);
    objects.push_back({{"object", name}, {"true_cells", truth.count()}, {"laser_hits", laser.n_hi}, {"fused_hits", fused.n_hi},
                       {"laser_false_alarms", laser.n_fa}, {"fused_false_alarms", fused.n_fa}});
  };
  for (std::size_t k = 0; k < bounds.size(); ++k) {
    const sim::ObjectBounds& b = bounds[k];
    const bool ground = k < scene.grounds.size();
    const auto inside = [&](const OccupiedCells& all, const OccupiedCells& above) { return cells_in_box(ground ? all : above, b.min_o_m, b.max_o_m); };
    const OccupiedCells truth = inside(ot_g, g_above), t = inside(ot_t, t_above), f = inside(ot_f, f_above);
    add_row(b.name, truth, t, f);
    near_g = union_of(near_g, truth);
    near_t = union_of(near_t, t);
    near_f = union_of(near_f, f);
  }
  add_row("away from every object", difference_of(ot_g, near_g), difference_of(ot_t, near_t), difference_of(ot_f, near_f));
  return objects;
}

std::string share_text(const json& share) {
  if (share.is_null()) return "none (the camera saw none)";
  std::ostringstream text;
  text << std::setprecision(3) << 100.0 * share.get<double>() << " %";
  return text.str();
}

void write_tree(const octomap::OcTree& tree, const fs::path& bt) {
  write_map(tree, bt);
  const fs::path png = fs::path(bt).replace_extension(".png");
  write_view(tree, png);
}

struct Check {
  std::string name;
  bool passed = false;
  std::string detail;
  bool sets_status = true;  ///< false: a failure is explained by a file, not an error of the run
};

std::vector<Check> checks_of(const ValidationMaps& maps, const OccupiedCells& ot_t, const DetectionRow& end) {
  const OccupiedCells& last_laser = maps.increments.back().laser;
  const double s_f = measures_of(end.s_f).eq_4_16, t_f = measures_of(end.t_f).eq_4_16;
  const double printed = printed_d_prime_s_f(end);
  return {{"OT_L,1:n equals OT_T cell for cell", last_laser.keys == ot_t.keys,
           std::to_string(last_laser.count()) + " and " + std::to_string(ot_t.count()) + " occupied cells, " +
               std::to_string(end.t_l.n_hi) + " shared"},
          {"n_Hi of OT_F reaches n_Tr (every laser obstacle in the fused map)", end.t_f.n_hi == end.t_f.n_tr,
           std::to_string(end.t_f.n_hi) + " of " + std::to_string(end.t_f.n_tr) + " (missing_laser_cells.csv explains the rest)", false},
          {"d'_S,F > d'_T,F at the end (d'_S,F as printed, over n_T)", printed > t_f,
           std::to_string(printed) + " against " + std::to_string(t_f)},
          {"the hit rate on OT_S exceeds d'_T,F at the end (bounded by the plane's share, ERR-4.21)", s_f > t_f,
           std::to_string(s_f) + " against " + std::to_string(t_f), false}};
}

// The validation's directory is written whole (docs/outputs.md).
ResultDirectoryKind validation_kind() { return marked_result_kind("fovx validate"); }

}  // namespace

int run_validate(const ValidateRequest& request, std::ostream& out, std::ostream& err) {
  const auto started = Clock::now();
  if (request.camera_step_px < 1) throw InvalidArgument("camera_step", "must be at least 1");
  if (request.tree_height < 1 || request.tree_height > 16) throw InvalidArgument("tree_height", "must lie in [1, 16]");
  MapRequest map_request;
  map_request.dataset_dir = request.dataset_dir;
  map_request.fusion = request.fusion;
  map_request.damaged_rows = request.damaged_rows;
  check_result_directory(request.out_dir, validation_kind());
  const std::unique_ptr<FusionSetup> setup = fusion_setup(map_request, "fovx validate", err);
  if (!setup->data.truth) throw FileError(request.dataset_dir, 0, "", "has no truth/: validation needs the simulator's ground truth");

  const sim::Scene scene = sim::load_scene(setup->data.truth->scene_file);
  ProgressReport progress(err, "fovx validate", request.quiet);
  const ValidationMaps maps = validation_maps(*setup, progress);
  const OccupiedCells ot_t = occupied_cells(*maps.ot_t), ot_f = occupied_cells(*maps.ot_f);
  const GroundSignal ground = ground_signal(*setup, scene, maps, ot_t);
  const TrueSurfaceCells truth = true_surface_cells(*setup, request.camera_step_px, ot_t.resolution_m);
  const OccupiedCells ot_g = truth.ot_g();
  const std::vector<DetectionRow> rows = detection_curves(maps.increments, ValidationSignals{ot_t, ground.ot_s, ot_g}, request.tree_height);
  const DetectionRow& end = rows.back();

  const std::vector<Check> checks = checks_of(maps, ot_t, end);
  const json ceiling = ceiling_json(ceiling_signals(scene, ot_t, ground, truth), ot_f, end);
  double duration_s = 0;
  write_result_directory(request.out_dir, validation_kind(), [&](const fs::path& dir) {
    write_curves_csv(dir / "curves.csv", rows);
    const FigureFiles figures = write_figures(dir, rows, CeilingLines{ceiling["seen_plane"].get<double>(), ceiling["attainable_d_s_f_printed"].get<double>()});
    const float hit_log_odds = static_cast<float>(log_odds(0.8));
    write_tree(*maps.ot_t, dir / "OT_T.bt");
    write_tree(*maps.ot_f, dir / "OT_F.bt");
    write_tree(*tree_of(ground.ot_s, hit_log_odds), dir / "OT_S.bt");
    write_tree(*tree_of(ot_g, hit_log_odds), dir / "OT_G.bt");
    json checks_json = json::array();
    for (const Check& c : checks) {
      checks_json.push_back({{"check", c.name}, {"passed", c.passed}, {"detail", c.detail}, {"sets_status", c.sets_status}});
    }
    json figures_json = json::array();
    for (const auto& [caption, file] : figures.files) figures_json.push_back({{"caption", caption}, {"file", file.filename().string()}});
    duration_s = seconds_since(started);
    const json summary{{"dataset", request.dataset_dir},
                       {"scans", rows.size()},
                       {"measurements", setup->rays.used},
                       {"data_duration_s", setup->data_duration_s()},
                       {"tree_height", request.tree_height},
                       {"ground_plane", fit_json(ground.fit)},
                       {"n_T", ot_t.count()},
                       {"n_S", ground.ot_s.count()},
                       {"n_G", ot_g.count()},
                       {"end", {{"t_s", end.t_s}, {"t_l", table_json(end.t_l)}, {"t_f", table_json(end.t_f)}, {"s_f", table_json(end.s_f)},
                                {"n_pl", end.n_pl()}, {"d_s_f_printed", printed_d_prime_s_f(end)},
                                {"g_l", table_json(*end.g_l)}, {"g_f", table_json(*end.g_f)}}},
                       {"ceiling", ceiling},
                       {"objects", objects_json(scene, ot_g, ot_t, ot_f, end.t_l.n)},
                       {"missing_laser_cells", missing_cells(dir / "missing_laser_cells.csv", maps, ot_t, ot_f, ground, ot_g)},
                       {"checks", checks_json},
                       {"figures", figures_json},
                       {"fusion", fusion_json(request.fusion, setup->model, maps.fusion)},
                       {"run_time_s", duration_s}};
    write_json(dir / "summary.json", summary);
  });

  const Measures t_l = measures_of(end.t_l), t_f = measures_of(end.t_f), s_f = measures_of(end.s_f);
  out << std::setprecision(4) << "validated " << rows.size() << " scans (" << setup->rays.used << " measurements): n_Tr = n_T = "
      << ot_t.count() << ", n_S = " << ground.ot_s.count() << ", n_G = " << ot_g.count() << "\n"
      << "  at the end (t = " << end.t_s << " s), eq. 4.16: d'_T,L = " << t_l.eq_4_16 << ", d'_T,F = " << t_f.eq_4_16
      << ", d'_S,F = " << printed_d_prime_s_f(end) << " (as printed, over n_T; the rate on OT_S " << s_f.eq_4_16 << ")\n"
      << "  signal detection d' = z(H) - z(F): d'_T,L = " << t_l.d_prime << ", d'_T,F = " << t_f.d_prime << ", d'_S,F = " << s_f.d_prime
      << "\n  against the true surfaces OT_G: hit rate laser " << measures_of(*end.g_l).eq_4_16 << ", fused "
      << measures_of(*end.g_f).eq_4_16 << "\n"
      << "  the ceiling: the camera saw " << ceiling["seen_plane"] << " of the " << ceiling["plane_beyond_ot_t"]
      << " plane cells beyond OT_T, so d'_S,F/d'_T,F could reach " << ceiling["attainable_ratio"].get<double>() << "; achieved "
      << ceiling["achieved_ratio"].get<double>() << ", the fused map holds " << share_text(ceiling["share_of_ceiling"])
      << " of those cells; " << ceiling["camera_only_obstacles"] << " obstacle cells only the camera saw\n";
  bool passed = true;
  for (const Check& c : checks) {
    out << "  check " << (c.passed ? "passed" : c.sets_status ? "FAILED" : "not met (explained, no error)") << ": " << c.name << " (" << c.detail << ")\n";
    passed = passed && (c.passed || !c.sets_status);
  }
  out << "  wrote " << (request.out_dir / "curves.csv").string() << ", summary.json, the figures and the trees beside it (" << duration_s << " s)\n";
  return passed ? 0 : 1;
}

}  // namespace fovx::cli
