#include "fovx/cli/map_command.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <ostream>

#include "fovx/cli/dataset_input.hpp"
#include "fovx/cli/fused_map_command.hpp"
#include "fovx/cli/map_outputs.hpp"
#include "fovx/cli/output_files.hpp"
#include "fovx/cli/progress_report.hpp"
#include "fovx/core/file_error.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/text_table.hpp"
#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/io/map_file_reader.hpp"
#include "fovx/map/enu_tree.hpp"
#include "fovx/map/free_marking_approaches.hpp"
#include "fovx/map/map_measures.hpp"
#include "fovx/map/map_view.hpp"
#include "fovx/pipeline/dataset_mapping.hpp"

namespace fovx::cli {

namespace fs = std::filesystem;

ApproachParameters chosen_approach(const ApproachChoice& c) {
  if (!c.preset.empty()) {
    if (!c.integration.empty()) throw InvalidArgument("preset", "give --preset or --integration, not both");
    return approach_preset(c.preset);
  }
  const std::string& kind = c.integration.empty() ? std::string("C") : c.integration;
  ApproachParameters config;
  if (kind == "plain" || kind == "andert") return approach_preset(kind);
  if (kind == "A") {
    config = approach_preset("A2");
    config.a_extra_levels = c.levels;
    config.name = "A(levels=" + std::to_string(c.levels) + ")";
  } else if (kind == "B") {
    config = approach_preset("B1");
    config.b_buffered_scans = c.buffered_scans;
    config.name = "B(scans=" + std::to_string(c.buffered_scans) + ")";
  } else if (kind == "C") {
    if (c.th_free < 0) throw InvalidArgument("th_free", "must be ≥ 0");
    if (c.th_occ < 0) throw InvalidArgument("th_occ", "must be ≥ 0");
    config = approach_preset("C1");
    config.c_tolerances = FreeMarkingTolerances{c.th_free, c.th_occ};
    config.name = "C(th_free=" + std::to_string(c.th_free) + ",th_occ=" + std::to_string(c.th_occ) + ")";
  } else {
    throw InvalidArgument("integration", "must be plain, A, B, andert or C, not '" + kind + "'");
  }
  return config;
}

namespace {

// Each scan is mapped as soon as it is read, so that memory does not grow with the flight. A dataset
// whose check fails is refused only after its readable rows were mapped, and then nothing is written.
MappedDataset dataset_mapped_while_read(const MapRequest& request, std::ostream& err) {
  require_dataset_directory(request.dataset_dir);
  ProgressReport progress(err, "fovx map", request.quiet);
  const long long scan_rows = data_rows_in(fs::path(request.dataset_dir) / dataset::files::scans);
  dataset::DatasetReport report;
  MappedDataset mapped = map_dataset_while_reading(
      request.dataset_dir,
      DatasetMappingParameters{request.resolution_m, request.approach, inverse_model_presets::laser_hit_p08(), request.clamping}, report,
      [&](long long scans_mapped) { progress("scans mapped", scans_mapped, scan_rows); });
  accept_dataset_report(request.dataset_dir, "fovx map", request.damaged_rows, report, err);
  return mapped;
}

}  // namespace

int run_map(const MapRequest& request, std::ostream& out, std::ostream& err) {
  // The summary and the views are written beside the map under its name: any other ending would
  // overwrite one of them with another.
  const std::string ending = fs::path(request.output_bt).extension().string();
  if (ending != ".bt" && ending != ".ot") throw InvalidArgument("output", "must end in .bt or .ot, not '" + request.output_bt + "'");
  if (request.fusion) return run_fused_map(request, out, err);
  const fs::path bt = request.output_bt;
  const fs::path json_file = fs::path(bt).replace_extension(".json");
  const fs::path png_file = fs::path(bt).replace_extension(".png");
  check_output_paths({bt, json_file, png_file});
  const MappedDataset mapped = dataset_mapped_while_read(request, err);
  if (!mapped.map) {
    err << "fovx map: " << request.dataset_dir << ": no scan could be read\n";
    return 2;
  }
  const RayCounts& rays = mapped.rays;
  if (rays.used == 0) {
    err << "fovx map: " << request.dataset_dir << ": no reading makes a ray (" << rays.before_navigation
        << " before the first navigation solution, " << rays.no_echo << " without echo); nothing to map\n";
    return 2;
  }
  const octomap::OcTree& map = *mapped.map;
  const MapStatistics& statistics = mapped.statistics;

  if (bt.has_parent_path()) fs::create_directories(bt.parent_path());
  // The map, its view and its summary appear together; the summary is renamed last and names the map
  // it describes (docs/outputs.md).
  StagedFiles files;
  const MapFileRecord written = stage_map(files, map, bt, request.frame);
  stage_view(files, map, png_file);
  const LeafCounts leaves = leaf_counts(map);
  nlohmann::ordered_json summary{{"dataset", request.dataset_dir},
                                 {"map_file", map_file_json(written)},
                                 {"approach", approach_json(request.approach)},
                                 {"resolution_m", request.resolution_m},
                                 {"map_frame", map_frame_description(request.frame)},
                                 {"clamping", request.clamping},
                                 {"scans", statistics.scans},
                                 {"rays", statistics.rays},
                                 {"readings_skipped", readings_json(rays)},
                                 {"cell_updates", statistics.cell_updates},
                                 {"occupied_leaves", leaves.occupied},
                                 {"free_leaves", leaves.free},
                                 {"mapping_time_s", mapped.mapping_time_s},
                                 {"data_duration_s", mapped.data_duration_s},
                                 {"tree_memory_bytes", mapped.tree_memory_bytes},
                                 {"peak_rss_mib", peak_rss_mib()}};
  if (mapped.holes) {
    summary["true_surface_cells"] = mapped.holes->surface_cells;
    summary["holes"] = mapped.holes->holes;
  }
  files.stage(json_file, json_text(summary));
  files.commit();
  out << "mapped " << statistics.scans << " scans (" << statistics.rays << " rays) with " << request.approach.name << " at "
      << request.resolution_m << " m in " << mapped.mapping_time_s << " s: " << leaves.occupied << " occupied, " << leaves.free
      << " free leaves";
  if (mapped.holes) out << ", " << mapped.holes->holes << " holes of " << mapped.holes->surface_cells << " surface cells";
  out << "\n  wrote " << bt.string() << ", " << json_file.string() << ", " << png_file.string() << "\n";
  return 0;
}

int run_map_view(const std::string& map_file, const std::string& png_file, MapFrame frame, std::ostream& out, std::ostream& err) {
  MapFile map = read_map_file(map_file);
  if (const auto mismatch = summary_mismatch(map_file)) err << "fovx map --view: warning: " << *mismatch << "\n";
  // ENU and o differ by a swap of x and y and a mirrored z, which undoes itself.
  if (frame == MapFrame::enu) map.tree = tree_in_enu(*map.tree);
  write_png(png_file, occupancy_views(*map.tree, map.has_probabilities() ? ViewColouring::by_probability : ViewColouring::occupied_only));
  out << "wrote " << png_file
      << (map.has_probabilities() ? ": occupied cells coloured by p\n"
                                  : ": occupied cells in one colour (a .bt holds no probabilities; a .ot does)\n");
  return 0;
}

}  // namespace fovx::cli
