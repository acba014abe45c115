#include "fovx/cli/validate_command.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "fovx/cli/fusion_request.hpp"
#include "fovx/cli/map_outputs.hpp"
#include "fovx/cli/output_files.hpp"
#include "fovx/cli/progress_report.hpp"
#include "fovx/core/result_directory.hpp"
#include "fovx/map/occupancy.hpp"
#include "fovx/pipeline/validation_run.hpp"
#include "fovx/report/line_chart.hpp"
#include "fovx/sim/scenario.hpp"

namespace fovx::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

json ceiling_json(const CeilingOutcome& outcome) {
  const ExtensionCeiling& c = outcome.ceiling;
  return json{{"plane_beyond_ot_t", c.plane_beyond_ot_t},
              {"seen_plane", c.seen_plane},
              {"camera_only_obstacles", c.camera_only_obstacles},
              {"attainable_d_s_f_printed", c.attainable_d_s_f_printed},
              {"attainable_ratio", c.attainable_d_s_f_printed},
              {"achieved_ratio", outcome.achieved_ratio},
              {"share_of_ceiling", std::isnan(outcome.share_of_ceiling) ? json(nullptr) : json(outcome.share_of_ceiling)}};
}

void write_table_columns(std::ostream& csv, const ContingencyTable& t) {
  const TableMeasures m = table_measures(t);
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
  c38.series = {{"d'_T,L", kGrey, column(rows, [](const DetectionRow& r) { return table_measures(r.t_l).eq_4_16; })},
                {"d'_T,F", kBlue, column(rows, [](const DetectionRow& r) { return table_measures(r.t_f).eq_4_16; })},
                {"d'_S,F (as printed)", kGreen, column(rows, printed_d_prime_s_f)},
                {"d'_S,F attainable (ceiling)", kPurple, level_d},
                {"d'_S,F (rate on OT_S)", kOrange, column(rows, [](const DetectionRow& r) { return table_measures(r.s_f).eq_4_16; })}};
  add_figure(figures, dir / "fig_4_38.png",
             "Fig. 4.38: eq. 4.16 of both maps; d'_S,F as printed divides by n_T, the rate on OT_S by n_S (ERR-4.21)", c38);
  auto sdt = chart("Fig. 4.38 with signal detection's d' = z(H) - z(F)", rows, "d'");
  sdt.series = {{"d'_T,L", kGrey, column(rows, [](const DetectionRow& r) { return table_measures(r.t_l).d_prime; })},
                {"d'_T,F", kBlue, column(rows, [](const DetectionRow& r) { return table_measures(r.t_f).d_prime; })},
                {"d'_S,F", kGreen, column(rows, [](const DetectionRow& r) { return table_measures(r.s_f).d_prime; })}};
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
  const TableMeasures m = table_measures(t);
  return json{{"n_occ", t.n_occ()}, {"n_hi", t.n_hi},       {"n_fa", t.n_fa},      {"n_tr", t.n_tr},
              {"n", t.n},           {"eq_4_16", m.eq_4_16}, {"d_prime", m.d_prime}};
}

json fit_json(const GroundPlaneFit& f) {
  return json{{"centroid_o_m", {f.plane.centroid.x(), f.plane.centroid.y(), f.plane.centroid.z()}},
              {"normal_o", {f.plane.normal.x(), f.plane.normal.y(), f.plane.normal.z()}},
              {"ground_hits", f.count},
              {"share_of_hits", f.share},
              {"max_m", f.max_m},
              {"median_m", f.median_m},
              {"upper_quartile_m", f.upper_quartile_m}};
}

// The cells OT_T holds occupied and the final OT_F does not, as a file, and their counts.
json missing_cells_json(const fs::path& file, const std::vector<MissingCell>& missing) {
  std::ofstream csv(file);
  csv << std::setprecision(10) << "north_m,east_m,down_m,fused_state,fused_log_odds,on_ground_plane,on_true_surface\n";
  long long free_cells = 0, unknown = 0, on_plane = 0, on_truth = 0;
  for (const MissingCell& m : missing) {
    (m.fused_log_odds ? free_cells : unknown) += 1;
    on_plane += m.on_ground_plane;
    on_truth += m.on_true_surface;
    const octomap::point3d& c = m.centre_o_m;
    csv << c.x() << "," << c.y() << "," << c.z() << "," << (m.fused_log_odds ? "free" : "unknown") << ",";
    if (m.fused_log_odds) csv << *m.fused_log_odds;
    csv << "," << m.on_ground_plane << "," << m.on_true_surface << "\n";
  }
  close_checked(csv, file);
  return json{{"cells", static_cast<long long>(missing.size())},
              {"free_in_fused", free_cells},
              {"unknown_in_fused", unknown},
              {"on_ground_plane", on_plane},
              {"on_true_surface", on_truth},
              {"file", file.filename().string()}};
}

json objects_json(const std::vector<ObjectOutcome>& objects) {
  json rows = json::array();
  for (const ObjectOutcome& o : objects) {
    rows.push_back({{"object", o.object},
                    {"true_cells", o.true_cells},
                    {"laser_hits", o.laser_hits},
                    {"fused_hits", o.fused_hits},
                    {"laser_false_alarms", o.laser_false_alarms},
                    {"fused_false_alarms", o.fused_false_alarms}});
  }
  return rows;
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

// The validation's directory is written whole (docs/outputs.md).
ResultDirectoryKind validation_kind() { return marked_result_kind("fovx validate"); }

}  // namespace

int run_validate(const ValidateRequest& request, std::ostream& out, std::ostream& err) {
  const auto started = Clock::now();
  const ValidationParameters settings{request.camera_step_px, request.tree_height};
  require_validation_parameters(settings);
  MapRequest map_request;
  map_request.dataset_dir = request.dataset_dir;
  map_request.fusion = request.fusion;
  map_request.damaged_rows = request.damaged_rows;
  check_result_directory(request.out_dir, validation_kind());
  const std::unique_ptr<FusionRunInputs> setup = fusion_run_inputs(map_request, "fovx validate", err);
  const sim::Scene scene = sim::load_scene(required_truth(setup->data).scene_file);
  ProgressReport progress(err, "fovx validate", request.quiet);
  const ValidationRun run = validation_run(*setup, scene, settings, std::ref(progress));
  const std::vector<DetectionRow>& rows = run.rows;
  const DetectionRow& end = run.end();
  const OccupiedCells &ot_t = run.ot_t_cells, &ot_g = run.ot_g;
  const GroundSignal& ground = run.ground;

  const json ceiling = ceiling_json(run.ceiling);
  double duration_s = 0;
  write_result_directory(request.out_dir, validation_kind(), [&](const fs::path& dir) {
    write_curves_csv(dir / "curves.csv", rows);
    const FigureFiles figures =
        write_figures(dir, rows, CeilingLines{ceiling["seen_plane"].get<double>(), ceiling["attainable_d_s_f_printed"].get<double>()});
    const float hit_log_odds = static_cast<float>(log_odds(0.8));
    write_tree(*run.ot_t, dir / "OT_T.bt");
    write_tree(*run.ot_f, dir / "OT_F.bt");
    write_tree(*tree_of(ground.ot_s, hit_log_odds), dir / "OT_S.bt");
    write_tree(*tree_of(ot_g, hit_log_odds), dir / "OT_G.bt");
    json checks_json = json::array();
    for (const ValidationCheck& c : run.checks) {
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
                       {"end",
                        {{"t_s", end.t_s},
                         {"t_l", table_json(end.t_l)},
                         {"t_f", table_json(end.t_f)},
                         {"s_f", table_json(end.s_f)},
                         {"n_pl", end.n_pl()},
                         {"d_s_f_printed", printed_d_prime_s_f(end)},
                         {"g_l", table_json(*end.g_l)},
                         {"g_f", table_json(*end.g_f)}}},
                       {"ceiling", ceiling},
                       {"objects", objects_json(run.objects)},
                       {"missing_laser_cells", missing_cells_json(dir / "missing_laser_cells.csv", run.missing_laser_cells)},
                       {"checks", checks_json},
                       {"figures", figures_json},
                       {"fusion", fusion_json(request.fusion, setup->model, run.fusion)},
                       {"run_time_s", duration_s}};
    write_json(dir / "summary.json", summary);
  });

  const TableMeasures t_l = table_measures(end.t_l), t_f = table_measures(end.t_f), s_f = table_measures(end.s_f);
  out << std::setprecision(4) << "validated " << rows.size() << " scans (" << setup->rays.used
      << " measurements): n_Tr = n_T = " << ot_t.count() << ", n_S = " << ground.ot_s.count() << ", n_G = " << ot_g.count() << "\n"
      << "  at the end (t = " << end.t_s << " s), eq. 4.16: d'_T,L = " << t_l.eq_4_16 << ", d'_T,F = " << t_f.eq_4_16
      << ", d'_S,F = " << printed_d_prime_s_f(end) << " (as printed, over n_T; the rate on OT_S " << s_f.eq_4_16 << ")\n"
      << "  signal detection d' = z(H) - z(F): d'_T,L = " << t_l.d_prime << ", d'_T,F = " << t_f.d_prime << ", d'_S,F = " << s_f.d_prime
      << "\n  against the true surfaces OT_G: hit rate laser " << table_measures(*end.g_l).eq_4_16 << ", fused "
      << table_measures(*end.g_f).eq_4_16 << "\n"
      << "  the ceiling: the camera saw " << ceiling["seen_plane"] << " of the " << ceiling["plane_beyond_ot_t"]
      << " plane cells beyond OT_T, so d'_S,F/d'_T,F could reach " << ceiling["attainable_ratio"].get<double>() << "; achieved "
      << ceiling["achieved_ratio"].get<double>() << ", the fused map holds " << share_text(ceiling["share_of_ceiling"])
      << " of those cells; " << ceiling["camera_only_obstacles"] << " obstacle cells only the camera saw\n";
  bool passed = true;
  for (const ValidationCheck& c : run.checks) {
    out << "  check "
        << (c.passed        ? "passed"
            : c.sets_status ? "FAILED"
                            : "not met (explained, no error)")
        << ": " << c.name << " (" << c.detail << ")\n";
    passed = passed && (c.passed || !c.sets_status);
  }
  out << "  wrote " << (request.out_dir / "curves.csv").string() << ", summary.json, the figures and the trees beside it (" << duration_s
      << " s)\n";
  return passed ? 0 : 1;
}

}  // namespace fovx::cli
