#include "fovx/cli/fused_map_command.hpp"

#include <filesystem>
#include <functional>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>

#include "fovx/cli/fusion_request.hpp"
#include "fovx/cli/map_outputs.hpp"
#include "fovx/cli/output_files.hpp"
#include "fovx/cli/progress_report.hpp"
#include "fovx/core/file_error.hpp"
#include "fovx/map/leaf_comparison.hpp"
#include "fovx/map/map_measures.hpp"
#include "fovx/pipeline/fused_map_run.hpp"

namespace fovx::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

MapFileRecord staged_with_view(StagedFiles& staged, const octomap::OcTree& map, const fs::path& bt, MapFrame frame) {
  const MapFileRecord record = stage_map(staged, map, bt, frame);
  stage_view(staged, map, fs::path(bt).replace_extension(".png"));
  return record;
}

// OT_F at bt with its summary and views, the laser-only map beside it as _laser, and the view of what
// OT_F adds as _added.png.
struct MapFiles {
  fs::path fused_bt, laser_bt, added_png, json;
  MapFrame frame;

  MapFiles(const fs::path& bt, MapFrame map_frame)
      : fused_bt(bt),
        laser_bt(fs::path(bt).replace_extension().string() + "_laser" + bt.extension().string()),
        added_png(fs::path(bt).replace_extension().string() + "_added.png"),
        json(fs::path(bt).replace_extension(".json")),
        frame(map_frame) {}

  std::vector<fs::path> all() const {
    return {fused_bt, fs::path(fused_bt).replace_extension(".png"), laser_bt, fs::path(laser_bt).replace_extension(".png"), added_png,
            json};
  }
};

struct WrittenMaps {
  MapFileRecord fused, laser_only;
  long long occupied_only_in_fused = 0;
};

// The maps and their views staged, and the count of cells occupied only in OT_F.
WrittenMaps staged_maps_and_views(StagedFiles& staged, const octomap::OcTree& fused, const octomap::OcTree& laser_only,
                                  const MapFiles& files) {
  if (files.fused_bt.has_parent_path()) fs::create_directories(files.fused_bt.parent_path());
  WrittenMaps written;
  written.fused = staged_with_view(staged, fused, files.fused_bt, files.frame);
  written.laser_only = staged_with_view(staged, laser_only, files.laser_bt, files.frame);
  const auto added = occupied_only_in(fused, laser_only);
  stage_view(staged, *added, files.added_png);
  written.occupied_only_in_fused = leaf_counts(*added).occupied;
  return written;
}

}  // namespace

int run_fused_map(const MapRequest& request, std::ostream& out, std::ostream& err) {
  const FusionRequest& fusion = *request.fusion;
  const MapFiles files(request.output_bt, request.frame);
  check_output_paths(files.all());
  const std::unique_ptr<FusionRunInputs> setup = fusion_run_inputs(request, "fovx map", err);
  const dataset::Dataset& data = setup->data;
  const FusionModelParameters& model = setup->model;
  const int frames = static_cast<int>(data.frames.size());
  if (frames == 0) err << "fovx map: " << request.dataset_dir << " has no camera frame: the fused map is the laser-only map\n";

  ProgressReport report(err, "fovx map", request.quiet);
  const FusedMapRun run = fused_map_run(*setup, request.clamping, std::ref(report));
  const FusedMapStatistics& s = run.fusion;
  const auto& map_f = run.fused;
  const auto& map_l = run.laser_only;
  // The maps, views and summary appear together; the summary, renamed last, names the maps (docs/outputs.md).
  StagedFiles staged;
  const WrittenMaps written = staged_maps_and_views(staged, *map_f, *map_l, files);
  const double fused_s = s.times.laser_s + s.times.cooperative_s + s.times.competitive_s;
  const double duration_s = setup->data_duration_s();
  json summary{
      {"dataset", request.dataset_dir},
      {"map_files", {{"fused", map_file_json(written.fused)}, {"laser_only", map_file_json(written.laser_only)}}},
      {"approach", approach_json(request.approach)},
      {"resolution_m", request.resolution_m},
      {"map_frame", map_frame_description(request.frame)},
      {"clamping", request.clamping},
      {"fusion", fusion_json(fusion, model, s)},
      {"scans", run.fused_statistics.scans},
      {"rays", run.fused_statistics.rays},
      {"readings_skipped", readings_json(setup->rays)},
      {"cell_updates", run.fused_statistics.cell_updates},
      {"data_duration_s", duration_s},
      {"mapping_time_s",
       {{"laser", s.times.laser_s}, {"cooperative", s.times.cooperative_s}, {"competitive", s.times.competitive_s}, {"total", fused_s}}},
      {"real_time_factor", duration_s / fused_s},
      {"fused", tree_json(*map_f, data)},
      {"laser_only", tree_json(*map_l, data)},
      {"laser_only_mapping_time_s", run.laser_only_s},
      {"occupied_beyond_laser_only", written.occupied_only_in_fused},
      {"peak_rss_mib", peak_rss_mib()}};
  const fs::path& bt = files.fused_bt;
  const fs::path& json_file = files.json;
  staged.stage(json_file, json_text(summary));
  staged.commit();
  const auto made = s.exposures.count("made") ? s.exposures.at("made") : 0;
  out << std::setprecision(3) << "fused " << run.fused_statistics.scans << " scans and " << frames << " frames (" << made
      << " snapshots): " << s.point_rays << " approximated points; " << summary["fused"]["occupied_leaves"].get<long long>()
      << " occupied leaves (laser only " << summary["laser_only"]["occupied_leaves"].get<long long>() << "), "
      << summary["occupied_beyond_laser_only"].get<long long>() << " beyond it; " << fused_s << " s for " << duration_s << " s of data ("
      << duration_s / fused_s << "× real time)\n"
      << "  wrote " << bt.string() << ", " << json_file.string() << ", the views beside them, " << files.laser_bt.string() << " and "
      << files.added_png.string() << "\n";
  return 0;
}

}  // namespace fovx::cli
