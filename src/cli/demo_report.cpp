#include "fovx/cli/demo_report.hpp"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "fovx/cli/output_files.hpp"
#include "fovx/core/atomic_file.hpp"
#include "fovx/core/file_error.hpp"
#include "fovx/report/html_report.hpp"
#include "fovx/report/validation_outcome.hpp"

namespace fovx::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using report::ReportImage;
using report::ReportSection;
using report::ReportTable;

json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw FileError(file, 0, "", "is missing: the demo did not write it");
  const json j = json::parse(in, nullptr, false);
  if (j.is_discarded()) throw FileError(file, 0, "", "is not valid JSON");
  return j;
}

ReportImage image(const fs::path& file, const std::string& caption) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FileError(file, 0, "", "is missing: the demo did not write it");
  return ReportImage{caption, std::vector<unsigned char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>())};
}

std::string number(double v, const char* format = "%.4g") {
  char text[40];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

std::string count(const json& v) { return std::to_string(v.get<long long>()); }

std::string frame_name(int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06d", frame);
  return name;
}

ReportSection free_marking_section(const DemoOutputs& o) {
  ReportSection s{"Laser-only mapping: the free-marking remedy C(4) against plain insertion (§3.2.5)", {}, {}, {}, {}};
  s.paragraphs.push_back(
      "Plain insertion clears cells the laser hit from a neighbouring beam's ray; C(4) tolerates th_free = 2 "
      "free cells between occupied ones. A hole is a cell that holds a true laser hit and is not occupied.");
  ReportTable t{"Maps of every scan at d_m = 0.5 m", {"approach", "occupied leaves", "free leaves", "holes", "cells the laser hit"}, {}};
  for (const char* preset : {"C4", "plain"}) {
    const json m = read_json(o.dir / ("meadow_" + std::string(preset) + ".json"));
    t.rows.push_back({preset, count(m["occupied_leaves"]), count(m["free_leaves"]), count(m["holes"]), count(m["true_surface_cells"])});
    s.images.push_back(image(o.dir / ("meadow_" + std::string(preset) + ".png"), std::string("The map with ") + preset));
  }
  s.tables.push_back(t);
  s.commands = {"fovx map " + o.dataset.string() + " -o meadow_C4.bt --preset C4",
                "fovx map " + o.dataset.string() + " -o meadow_plain.bt --preset plain"};
  return s;
}

ReportSection snapshot_section(const DemoOutputs& o) {
  ReportSection s{"Cooperative fusion: one snapshot (§4.4, Figs. 4.29–4.30)", {}, {}, {}, {}};
  s.paragraphs.push_back(
      "Camera edges above and below the laser's cut, the trapezoids between them and the planes fitted to the "
      "buffered scans give surface polygons; their range along every pixel's ray is compared with the truth.");
  const std::string f = frame_name(o.fused_frame);
  s.images = {image(o.fuse_dir / (f + "_scan_edges.png"), "Fig. 4.29a: the latest scan (red) and the edges above (blue) and below (green)"),
              image(o.fuse_dir / (f + "_trapezoids.png"), "Fig. 4.29b: the segments, yellow with a plane"),
              image(o.fuse_dir / (f + "_buffer.png"), "Fig. 4.30a: the buffered scans"),
              image(o.fuse_dir / (f + "_range.png"), "Fig. 4.30b: the polygons' range along each pixel's ray"),
              image(o.fuse_dir / (f + "_range_error.png"), "The range error against the truth")};
  s.commands = {"fovx fuse " + o.dataset.string() + " -o fuse --frame " + std::to_string(o.fused_frame)};
  return s;
}

// The fused maps of §4.5 with C(4) and A(3), and what each keeps of the goal posts (docs/validation.md).
ReportSection fused_map_section(const DemoOutputs& o) {
  ReportSection s{"Competitive fusion: the fused map OT_F of every scan and frame (§4.5), and the goal posts", {}, {}, {}, {}};
  s.paragraphs.push_back(
      "The laser's rays (with the map's remedy) and the approximated points' rays, each with its own "
      "significance, go into one OcTree. C(4) frees most cells of the thin goal posts: beams passing beside a "
      "post end more than th_free cells behind it. A(3) inserts at 0.125 m and reads out the maximum of the fine "
      "cells, and keeps them.");
  ReportTable t{"The cells with a true laser hit on each post (above the ground's cells) that a map holds occupied",
                {"map", "occupied leaves", "holes", "left post", "right post", "real-time factor"},
                {}};
  const auto post = [](const json& tree, std::size_t k) {
    const json& c = tree["cylinders"];
    return k < c.size() ? count(c[k]["occupied"]) + " of " + count(c[k]["seen_cells"]) : std::string("-");
  };
  for (const char* preset : {"C4", "A3"}) {
    const std::string name = "meadow_fused_" + std::string(preset);
    const json m = read_json(o.dir / (name + ".json"));
    for (const std::string tree : {"laser_only", "fused"}) {
      const bool fused = tree == "fused";
      const json& j = m[tree];
      t.rows.push_back({(fused ? "OT_F, " : "laser only, ") + std::string(preset), count(j["occupied_leaves"]), count(j["holes"]),
                        post(j, 0), post(j, 1), fused ? number(m["real_time_factor"].get<double>(), "%.2f") : ""});
    }
    s.images.push_back(image(o.dir / (name + ".png"), std::string("OT_F with ") + preset + " (the posts stand at 20 m north)"));
  }
  s.tables.push_back(t);
  s.commands = {"fovx map " + o.dataset.string() + " --fusion -o meadow_fused_C4.bt",
                "fovx map " + o.dataset.string() + " --fusion --preset A3 --point-rule plain -o meadow_fused_A3.bt"};
  return s;
}

// Per object of the scene: its true cells and what each map found there.
ReportTable objects_table(const json& v) {
  ReportTable t{"Per object: the true cells the sensors saw (OT_G) and what each map holds of them",
                {"object", "true cells", "laser hits", "fused hits", "laser false alarms", "fused false alarms"},
                {}};
  for (const json& o : v["objects"]) {
    t.rows.push_back({o["object"], count(o["true_cells"]), count(o["laser_hits"]), count(o["fused_hits"]), count(o["laser_false_alarms"]),
                      count(o["fused_false_alarms"])});
  }
  return t;
}

// The end of the flight, both maps against the three signals.
ReportTable end_tables(const json& end) {
  ReportTable tables{"Table 4.3 at the end", {"test against signal", "n_Occ", "n_Hi", "n_Fa", "n_Tr", "eq. 4.16", "d'"}, {}};
  for (const auto& [key, name] : std::vector<std::pair<std::string, std::string>>{{"t_l", "OT_L against OT_T"},
                                                                                  {"t_f", "OT_F against OT_T"},
                                                                                  {"s_f", "OT_F against OT_S"},
                                                                                  {"g_l", "OT_L against OT_G"},
                                                                                  {"g_f", "OT_F against OT_G"}}) {
    const json& e = end[key];
    tables.rows.push_back({name, count(e["n_occ"]), count(e["n_hi"]), count(e["n_fa"]), count(e["n_tr"]),
                           number(e["eq_4_16"].get<double>()), number(e["d_prime"].get<double>())});
  }
  return tables;
}

ReportTable checks_table(const json& v) {
  ReportTable checks{"Checks", {"check", "result", "detail"}, {}};
  for (const json& c : v["checks"]) {
    const std::string result = c["passed"].get<bool>() ? "passed" : c["sets_status"].get<bool>() ? "FAILED" : "not met (explained)";
    checks.rows.push_back({c["check"], result, c["detail"]});
  }
  return checks;
}

// The dissertation's numbers beside ours.
ReportTable comparison_table(const json& v) {
  const json& end = v["end"];
  const json& fit = v["ground_plane"];
  const double d_t_f = end["t_f"]["eq_4_16"].get<double>(), d_s_f = end["d_s_f_printed"].get<double>();
  ReportTable t{"The dissertation's numbers and ours (meadow, end of the flight)", {"quantity", "dissertation", "fovx"}, {}};
  t.rows = {{"measurements of OT_T", "274036", count(v["measurements"])},
            {"occupied voxels of OT_T (n_Tr)", "4831", count(v["n_T"])},
            {"share of the hits used for E_G", "99.4 %", number(100.0 * fit["share_of_hits"].get<double>(), "%.1f %%")},
            {"E_G: max / median / upper quartile of the distances [m]", "0.55 / 0.08 / 0.1",
             number(fit["max_m"].get<double>(), "%.2f") + " / " + number(fit["median_m"].get<double>(), "%.3f") + " / " +
                 number(fit["upper_quartile_m"].get<double>(), "%.3f")},
            {"d'_T,L at the end (eq. 4.16)", "1", number(end["t_l"]["eq_4_16"].get<double>())},
            {"d'_T,F at the end (eq. 4.16)", "→ 1", number(d_t_f)},
            {"d'_S,F at the end, as printed: (n_Hi + n_Pl)/n_T − F", "", number(d_s_f)},
            {"d'_S,F / d'_T,F", "2.4 (\"+140 %\", at t ≈ 16.23 s)", number(d_s_f / d_t_f)},
            {"the ceiling: d'_S,F / d'_T,F of a perfect fusion of this flight (ALG-extension-ceiling)", "",
             number(v["ceiling"]["attainable_ratio"].get<double>())},
            {"plane cells beyond OT_T the camera saw / share of them in OT_F", "",
             count(v["ceiling"]["seen_plane"]) + " / " +
                 (v["ceiling"]["share_of_ceiling"].is_null() ? std::string("none")
                                                             : number(100.0 * v["ceiling"]["share_of_ceiling"].get<double>(), "%.1f %%"))},
            {"hit rate on OT_S, (n_Hi + n_Pl)/n_S − F (ERR-4.21)", "", number(end["s_f"]["eq_4_16"].get<double>())},
            {"n_Pl: plane cells in OT_F / plane cells of OT_S beyond OT_T", "",
             count(end["n_pl"]) + " / " + std::to_string(v["n_S"].get<long long>() - v["n_T"].get<long long>())},
            {"n_Hi / n_Tr of OT_F at the end", "→ 1", count(end["t_f"]["n_hi"]) + " / " + count(end["t_f"]["n_tr"])},
            {"d' = z(H) − z(F): T,L / T,F / S,F", "",
             number(end["t_l"]["d_prime"].get<double>()) + " / " + number(end["t_f"]["d_prime"].get<double>()) + " / " +
                 number(end["s_f"]["d_prime"].get<double>())},
            {"hit rate against the true surfaces OT_G: laser / fused", "",
             number(end["g_l"]["eq_4_16"].get<double>()) + " / " + number(end["g_f"]["eq_4_16"].get<double>())}};
  return t;
}

ReportSection validation_section(const DemoOutputs& o, const json& v) {
  ReportSection s{"Validation (§4.6.2): the fused map against the signals", {}, {}, {}, {}};
  s.paragraphs.push_back(
      "OT_T is the laser-only map of every scan (C(4)); OT_L,1:i and OT_F,1:i are the laser-only and the fused "
      "map after scan i; OT_S is OT_T with the cells the ground plane E_G cuts; OT_G, beyond the dissertation, "
      "holds the true surfaces the sensors saw. Eq. 4.16 is the hit rate minus the false-alarm rate (ERR-4.12); "
      "d' = z(H) − z(F) is signal detection's sensitivity index.");
  s.paragraphs.push_back(report::validation_outcome_text(v));
  s.tables = {comparison_table(v), end_tables(v["end"]), checks_table(v), objects_table(v)};
  for (const json& f : v["figures"]) s.images.push_back(image(o.validation / f["file"].get<std::string>(), f["caption"]));
  s.images.push_back(image(o.validation / "OT_S.png", "Fig. 4.34: OT_S, OT_T extended by the cells of E_G"));
  s.images.push_back(image(o.validation / "OT_F.png", "OT_F, the fused map of every scan and snapshot"));
  s.images.push_back(image(o.validation / "OT_G.png", "OT_G, the true surfaces the sensors saw"));
  s.commands = {"fovx validate " + o.dataset.string() + " -o validation"};
  return s;
}

ReportSection second_scenario_section(const DemoOutputs& o) {
  const json v = read_json(o.second_validation / "summary.json");
  ReportSection s{"A second scenario: a facade with an overhang, a tree trunk and a wire fence", {}, {}, {}, {}};
  s.paragraphs.push_back(
      "The dissertation names fine structures and overhangs as the method's weak points. Here the same pipeline "
      "runs unchanged on a flight towards a house whose facade carries a 3 m deep overhang at 5 m, past a tree "
      "trunk and over a wire fence of 1 cm bars. The per-object table shows where the extension adds cells "
      "and where it fails.");
  s.paragraphs.push_back(report::validation_outcome_text(v));
  s.tables = {objects_table(v), end_tables(v["end"]), checks_table(v)};
  for (const json& f : v["figures"]) {
    const std::string file = f["file"];
    if (file == "fig_4_38.png" || file == "fig_truth.png") s.images.push_back(image(o.second_validation / file, f["caption"]));
  }
  s.images.push_back(image(o.second_validation / "OT_F.png", "OT_F of the facade flight"));
  s.images.push_back(image(o.second_validation / "OT_G.png", "OT_G, the true surfaces the sensors saw"));
  s.commands = {"fovx simulate facade -o " + o.second_dataset.string(),
                "fovx validate " + o.second_dataset.string() + " -o facade_validation"};
  return s;
}

}  // namespace

fs::path write_demo_report(const DemoOutputs& o) {
  const json v = read_json(o.validation / "summary.json");
  report::Report r;
  r.title = "fovx: the field-of-view extension of a laser scanner by a camera (Krause 2016), on the simulated meadow";
  r.paragraphs = {
      "Made by fovx demo: the meadow overflight of §3.2.5/§4.6.2 simulated with ground truth, mapped laser-only and "
      "fused, and validated. Every number below is read from the files beside this page.",
      "Simulate the dataset: fovx simulate meadow -o " + o.dataset.string()};
  r.sections = {free_marking_section(o), snapshot_section(o), fused_map_section(o), validation_section(o, v), second_scenario_section(o)};
  const fs::path file = o.dir / kReportFile;
  write_file_atomically(file, report::report_html(r));
  return file;
}

}  // namespace fovx::cli
