#include "fovx/cli/fuse_command.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "fovx/cli/fuse_pictures.hpp"
#include "fovx/cli/output_files.hpp"
#include "fovx/cli/progress_report.hpp"
#include "fovx/core/file_error.hpp"
#include "fovx/core/index.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/core/result_directory.hpp"
#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/dataset/dataset_writer.hpp"
#include "fovx/pipeline/frame_fusion.hpp"
#include "fovx/sensors/inverse_sensor_model.hpp"

namespace fovx::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

constexpr double kPictureMaxErrorM = 2.0;

json vec_json(const Vec3& v) { return json{v.x(), v.y(), v.z()}; }
json vec_json(const Vec2& v) { return json{v.x(), v.y()}; }

const char* condition_name(PlaneCondition c) {
  switch (c) {
    case PlaneCondition::defined: return "defined";
    case PlaneCondition::too_few_points: return "too_few_points";
    case PlaneCondition::collinear: return "collinear";
  }
  return "";
}

const char* corner_name(CornerStatus c) {
  switch (c) {
    case CornerStatus::valid: return "valid";
    case CornerStatus::behind: return "behind";
    case CornerStatus::grazing: return "grazing";
    case CornerStatus::far: return "far";
  }
  return "";
}

// A number for JSON: null where it is not finite (an empty comparison has no quantiles).
json finite_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json truth_json(const RangeComparison& c) {
  const auto share = [&](long long n) { return c.pixels > 0 ? static_cast<double>(n) / static_cast<double>(c.pixels) : 0.0; };
  return json{{"pixels", c.pixels},
              {"covered", c.covered},
              {"coverage", share(c.covered)},
              {"beyond_laser", share(c.covered_beyond_laser)},
              {"against_sky", c.against_sky},
              {"compared", c.errors.count()},
              {"error_median_m", finite_or_null(c.errors.quantile_m(0.5))},
              {"error_p90_m", finite_or_null(c.errors.quantile_m(0.9))},
              {"within_0_25_m", finite_or_null(c.errors.share_within(0.25))},
              {"within_0_5_m", finite_or_null(c.errors.share_within(0.5))}};
}

json counts_json(const FusedFrame& r) {
  const Snapshot& s = r.snapshot;
  const SurfaceApproximation& a = s.approximation;
  const Segmentation& g = s.segmentation;
  return json{{"tail_beams", s.projected.tail.size()},
              {"buffer_beams", s.projected.buffer.size()},
              {"behind_camera", s.projected.behind_camera},
              {"outside_image", s.projected.outside_image},
              {"seeds", g.seeds.size()},
              {"seeds_on_edges", g.search.seeds_on_edges},
              {"U", g.search.U.size()},
              {"D", g.search.D.size()},
              {"singletons", g.upper.singletons + g.lower.singletons},
              {"single_column", g.trapezoids.single_column},
              {"crossed_legs", g.trapezoids.crossed_legs},
              {"segments", a.segments.size()},
              {"too_few_points", a.merge.too_few_points},
              {"collinear", a.merge.collinear},
              {"merged", a.merge.merged},
              {"ambiguous", a.merge.ambiguous},
              {"planes", a.planes.size()},
              {"corners_behind", a.corners_behind},
              {"corners_grazing", a.corners_grazing},
              {"corners_far", a.corners_far}};
}

json frame_summary_json(const FusedFrame& r) {
  json j{{"frame", r.frame}, {"t_c_s", r.t_c_s}, {"status", exposure_status_name(r.status)}};
  if (r.status != ExposureStatus::made) return j;
  j["axis"] = r.snapshot.segmentation.axis.axis == SearchAxis::columns ? "columns" : "rows";
  j["beta_rad"] = r.snapshot.segmentation.axis.beta_rad;
  j["counts"] = counts_json(r);
  if (r.truth) j["truth"] = truth_json(*r.truth);
  return j;
}

json planes_json(const FusedFrame& r) {
  json planes = json::array();
  for (const SnapshotPlane& p : r.snapshot.approximation.planes) {
    const Vec3 normal_o = r.T_o_from_c.rotation() * p.plane.normal;
    planes.push_back(json{{"segments", p.segments},
                          {"points", p.components.count},
                          {"centroid_c_m", vec_json(p.plane.centroid)},
                          {"normal_c", vec_json(p.plane.normal)},
                          {"centroid_o_m", vec_json(r.T_o_from_c * p.plane.centroid)},
                          {"normal_o", vec_json(normal_o)},
                          {"eigenvalues_m2", vec_json(p.components.eigenvalues)},
                          {"variance_m2", p.variance_m2},
                          {"sigma_e_m", p.sigma_e_m}});
  }
  return planes;
}

json segments_json(const FusedFrame& r) {
  json segments = json::array();
  for (const SnapshotSegment& s : r.snapshot.approximation.segments) {
    json corners_px = json::array();
    for (const Vec2& c : s.corners_px) corners_px.push_back(vec_json(c));
    json j{{"corners_px", corners_px}, {"points", s.points.size()}, {"condition", condition_name(s.condition)}, {"plane", s.plane}};
    if (s.plane >= 0) {
      json polygon = json::array();
      for (const PolygonCorner& c : s.polygon.corners) {
        json corner{{"status", corner_name(c.status)}, {"q_ideal_px", vec_json(c.q_ideal_px)}};
        if (c.status == CornerStatus::valid || c.status == CornerStatus::far) corner["p_o_m"] = vec_json(r.T_o_from_c * c.p_c);
        polygon.push_back(corner);
      }
      j["polygon"] = polygon;
    }
    segments.push_back(j);
  }
  return segments;
}

json frame_record_json(const FusedFrame& r) {
  json record = frame_summary_json(r);
  if (r.status == ExposureStatus::made) {
    record["segments"] = segments_json(r);
    record["planes"] = planes_json(r);
  }
  return record;
}

std::string frame_stem(int frame) { return "frame_" + fs::path(dataset::frame_image_name(frame)).stem().string(); }

void write_frame_details(const FusedFrame& r, const fs::path& dir, double max_range_m, std::ostream& out) {
  const std::string stem = frame_stem(r.frame);
  write_json(dir / (stem + ".json"), frame_record_json(r));
  out << "frame " << r.frame << " (t_c = " << r.t_c_s << " s): " << exposure_status_name(r.status);
  if (r.status != ExposureStatus::made) {
    out << ", no pictures\n";
    return;
  }
  write_png(dir / (stem + "_scan_edges.png"), scan_and_edges_picture(r.grey, r.snapshot));
  write_png(dir / (stem + "_trapezoids.png"), trapezoids_picture(r.grey, r.snapshot));
  write_png(dir / (stem + "_buffer.png"), buffer_picture(r.grey, r.snapshot));
  write_png(dir / (stem + "_range.png"), range_picture(r.range_m, max_range_m));
  if (r.truth) write_png(dir / (stem + "_range_error.png"), range_error_picture(r.range_m, r.true_range_m, kPictureMaxErrorM));
  out << ", " << r.snapshot.approximation.planes.size() << " planes from " << r.snapshot.approximation.segments.size() << " segments; "
      << stem << "_*.png\n";
}

// The range picture's scale: Z_max,F when it is finite, else the laser's reach (farther polygons are drawn
// as at that range).
double picture_range_m(const FrameFusionInputs& f) {
  const double z_max_f_m = f.inputs.snapshot.polygon.max_range_m;
  return std::isfinite(z_max_f_m) ? z_max_f_m : f.data.manifest.laser.max_range_m;
}

int chosen_frame(const FuseRequest& request, const dataset::Dataset& data) {
  const int frames = static_cast<int>(data.frames.size());
  if (request.frame) {
    if (*request.frame < 0 || *request.frame >= frames) {
      throw InvalidArgument("frame", "must lie in [0, " + std::to_string(frames) + ") for this dataset");
    }
    return *request.frame;
  }
  int best = 0;
  for (int k = 1; k < frames; ++k) {
    if (std::abs(data.frames[to_index(k)].t_exposure_s - *request.time_s) <
        std::abs(data.frames[to_index(best)].t_exposure_s - *request.time_s)) {
      best = k;
    }
  }
  return best;
}

// One row of truth_comparison.csv; frames without a comparison leave its columns empty.
void write_truth_row(std::ostream& csv, const FusedFrame& r) {
  csv << r.frame << "," << r.t_c_s << "," << exposure_status_name(r.status);
  const json t = r.truth ? truth_json(*r.truth) : json::object();
  for (const char* key : {"coverage", "beyond_laser", "against_sky", "error_median_m", "error_p90_m", "within_0_25_m", "within_0_5_m"}) {
    csv << "," << (t.contains(key) && !t[key].is_null() ? t[key].dump() : std::string());
  }
  csv << "\n";
}

int fuse_all(const FrameFusionInputs& f, const FuseRequest& request, const fs::path& dir, std::optional<int> picture_frame,
             std::ostream& out, std::ostream& err) {
  std::ofstream jsonl(dir / "frames.jsonl");
  std::ofstream csv(dir / "truth_comparison.csv");
  csv << "frame,t_c_s,status,coverage,beyond_laser,against_sky,error_median_m,error_p90_m,within_0_25_m,within_0_5_m\n";
  FrameTotals totals;
  const int frames = static_cast<int>(f.data.frames.size());
  ProgressReport progress(err, "fovx fuse", request.quiet);
  for (int k = 0; k < frames; ++k) {
    const FusedFrame r = fused_frame(f, f.data.frames[static_cast<std::size_t>(k)]);
    jsonl << frame_record_json(r).dump() << "\n";
    write_truth_row(csv, r);
    add_to(totals, r);
    if (picture_frame && *picture_frame == k) write_frame_details(r, dir, picture_range_m(f), out);
    progress("frames", k + 1, frames);
  }
  close_checked(jsonl, dir / "frames.jsonl");
  close_checked(csv, dir / "truth_comparison.csv");
  const RayCounts& c = f.readings;
  const json readings{{"used", c.used},
                      {"no_echo", c.no_echo},
                      {"too_close", c.too_close},
                      {"invalid", c.invalid},
                      {"before_navigation", c.before_navigation}};
  json summary{{"dataset", f.data.manifest.name},
               {"frames", frames},
               {"scans_buffered", f.inputs.buffer.scans},
               {"laser_readings", readings},
               {"status", totals.status}};
  if (f.data.truth) summary["truth"] = truth_json(totals.truth);
  write_json(dir / "summary.json", summary);
  out << "frames: " << frames;
  for (const auto& [status, count] : totals.status) out << ", " << status << " " << count;
  out << "\n";
  if (f.data.truth) {
    const json& t = summary["truth"];
    const auto shown = [](const json& x, double scale, const char* unit) {
      std::ostringstream text;
      if (x.is_null())
        text << "n/a";
      else
        text << std::setprecision(3) << scale * x.get<double>() << unit;
      return text.str();
    };
    out << "over all frames: coverage " << shown(t["coverage"], 100, " %") << " of the image, " << shown(t["beyond_laser"], 100, " %")
        << " beyond the laser's reach; range error median " << shown(t["error_median_m"], 1, " m") << ", 90th percentile "
        << shown(t["error_p90_m"], 1, " m") << ", within 0.25 m " << shown(t["within_0_25_m"], 100, " %") << ", within 0.5 m "
        << shown(t["within_0_5_m"], 100, " %") << "\n";
  }
  out << "written: frames.jsonl, truth_comparison.csv, summary.json in " << request.output_dir << "\n";
  return 0;
}

// The fusion's directory is written whole (docs/outputs.md).
ResultDirectoryKind fuse_kind() { return marked_result_kind("fovx fuse"); }

}  // namespace

int run_fuse(const FuseRequest& request, std::ostream& out, std::ostream& err) {
  if (!request.frame && !request.time_s && !request.all) throw InvalidArgument("frame", "give --frame N, --time T or --all");
  if (request.frame && request.time_s) throw InvalidArgument("frame", "give --frame or --time, not both");
  if (request.scans < 1) throw InvalidArgument("scans", "must be at least 1");
  if (request.time_s) require_finite(*request.time_s, "time");
  require_positive_or_infinite(request.z_max_f_m, "z_max_f");
  check_result_directory(request.output_dir, fuse_kind());
  const dataset::Dataset data = consumed_dataset(request.dataset_dir, "fovx fuse", request.damaged_rows, err);
  if (data.frames.empty()) throw FileError(request.dataset_dir, 0, "", "has no camera frame: nothing to fuse");
  std::optional<NavigationHistory> navigation = navigation_history(data);
  if (!navigation) throw FileError(request.dataset_dir, 0, "", "has no navigation solution: nothing can be placed in o");
  RayCounts readings;
  const std::vector<ScanRays> scans = dataset_scan_rays(data, readings);
  SnapshotParameters snapshot = snapshot_parameters_for(inverse_model_presets::laser_hit_p08());
  snapshot.polygon.max_range_m = request.z_max_f_m;
  const FrameFusionInputs f{
      data, readings,
      DatasetFusionInputs{data, scans, *navigation, Transform<frame::b, frame::c>::from_matrix(data.manifest.T_b_from_c, "T_b_from_c"),
                          snapshot, LaserBufferParameters{request.scans}},
      pixel_grid(data.manifest.camera)};
  const std::optional<int> picture_frame = request.frame || request.time_s ? std::optional<int>(chosen_frame(request, data)) : std::nullopt;
  int status = 0;
  write_result_directory(request.output_dir, fuse_kind(), [&](const fs::path& dir) {
    if (request.all) {
      status = fuse_all(f, request, dir, picture_frame, out, err);
      return;
    }
    write_frame_details(fused_frame(f, data.frames[static_cast<std::size_t>(*picture_frame)]), dir, picture_range_m(f), out);
  });
  return status;
}

}  // namespace fovx::cli
