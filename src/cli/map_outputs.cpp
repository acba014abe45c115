#include "fovx/cli/map_outputs.hpp"

#include <sys/resource.h>
#include <zlib.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#include "fovx/cli/output_files.hpp"
#include "fovx/core/atomic_file.hpp"
#include "fovx/core/file_error.hpp"
#include "fovx/io/stderr_silenced.hpp"
#include "fovx/map/enu_tree.hpp"
#include "fovx/map/map_measures.hpp"
#include "fovx/map/map_view.hpp"
#include "fovx/pipeline/cylinder_cells.hpp"
#include "fovx/sim/scenario.hpp"

namespace fovx::cli {

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

nlohmann::ordered_json approach_json(const ApproachParameters& a) {
  nlohmann::ordered_json j{{"name", a.name}};
  if (a.approach == FreeMarkingApproach::A) j["extra_levels"] = a.a_extra_levels;
  if (a.approach == FreeMarkingApproach::B) j["buffered_scans"] = a.b_buffered_scans;
  if (a.approach == FreeMarkingApproach::C) {
    j["th_free"] = a.c_tolerances.th_free;
    j["th_occ"] = a.c_tolerances.th_occ;
  }
  return j;
}

std::string map_frame_description(MapFrame frame) {
  return frame == MapFrame::enu ? "ENU: x east, y north, z up (metres from the origin of o)" : "o (NED): x north, y east, z down";
}

MapFileRecord map_file_record(const std::filesystem::path& file, const std::string& bytes) {
  const auto crc = crc32_z(crc32_z(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(bytes.data()), bytes.size());
  return MapFileRecord{file.filename().string(), bytes.size(), static_cast<std::uint32_t>(crc)};
}

nlohmann::ordered_json map_file_json(const MapFileRecord& record) {
  char hex[9];
  std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(record.crc32));
  return {{"name", record.name}, {"bytes", record.bytes}, {"crc32", hex}};
}

namespace {

std::string map_file_bytes(const octomap::OcTree& map, const std::filesystem::path& file, MapFrame frame) {
  const std::unique_ptr<octomap::OcTree> enu = frame == MapFrame::enu ? tree_in_enu(map) : nullptr;
  const octomap::OcTree& written = enu ? *enu : map;
  std::ostringstream bytes;
  bool encoded = false;
  {
    const StderrSilenced quiet;
    encoded = file.extension() == ".ot" ? written.write(bytes) : written.writeBinaryConst(bytes);
  }
  if (!encoded) throw FileError(file, 0, "", "cannot be written: OctoMap could not encode the map");
  return bytes.str();
}

}  // namespace

MapFileRecord write_map(const octomap::OcTree& map, const std::filesystem::path& file, MapFrame frame) {
  const std::string bytes = map_file_bytes(map, file, frame);
  write_file_atomically(file, bytes);
  return map_file_record(file, bytes);
}

MapFileRecord stage_map(StagedFiles& files, const octomap::OcTree& map, const std::filesystem::path& file, MapFrame frame) {
  const std::string bytes = map_file_bytes(map, file, frame);
  files.stage(file, bytes);
  return map_file_record(file, bytes);
}

namespace {

// The records a summary holds: map_file (fovx map), map_files.fused and .laser_only (fovx map --fusion).
std::vector<nlohmann::json> recorded_map_files(const nlohmann::json& summary) {
  std::vector<nlohmann::json> records;
  if (summary.contains("map_file")) records.push_back(summary["map_file"]);
  if (summary.contains("map_files") && summary["map_files"].is_object()) {
    for (const auto& [key, record] : summary["map_files"].items()) records.push_back(record);
  }
  return records;
}

}  // namespace

std::optional<std::string> summary_mismatch(const std::filesystem::path& map_file) {
  const std::filesystem::path summary_file = std::filesystem::path(map_file).replace_extension(".json");
  std::ifstream in(summary_file, std::ios::binary);
  if (!in) return std::nullopt;
  const nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
  if (summary.is_discarded() || !summary.is_object()) return std::nullopt;
  std::ifstream map_in(map_file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(map_in)), std::istreambuf_iterator<char>());
  const nlohmann::ordered_json actual = map_file_json(map_file_record(map_file, bytes));
  for (const nlohmann::json& record : recorded_map_files(summary)) {
    if (!record.is_object() || record.value("name", "") != actual["name"].get<std::string>()) continue;
    if (record.value("bytes", std::uintmax_t{0}) == actual["bytes"].get<std::uintmax_t>() &&
        record.value("crc32", "") == actual["crc32"].get<std::string>()) {
      return std::nullopt;
    }
    return summary_file.string() + " describes another " + actual["name"].get<std::string>() +
           " (its size or CRC-32 differ): a run of fovx map was stopped between writing the two; run it again";
  }
  return std::nullopt;
}

void write_view(const octomap::OcTree& map, const std::filesystem::path& png) { write_png(png, occupancy_views(map)); }

void stage_view(StagedFiles& files, const octomap::OcTree& map, const std::filesystem::path& png) {
  files.stage(png, png_bytes(png, occupancy_views(map)));
}

namespace {

// Per vertical cylinder of the scene (meadow's goal posts): the cells of its true laser hits and how
// many of them the map holds occupied (docs/validation.md, the goal posts).
nlohmann::ordered_json cylinders_json(const octomap::OcTree& map, const dataset::Dataset& data, const std::vector<Vec3>& truth_o) {
  const OccupiedCells occupied = occupied_cells(map);
  nlohmann::ordered_json cylinders = nlohmann::ordered_json::array();
  for (const CylinderCells& c : seen_cylinder_cells(sim::load_scene(data.truth->scene_file), truth_o, map.getResolution())) {
    cylinders.push_back({{"object", c.name}, {"seen_cells", c.seen.count()}, {"occupied", occupied_count(c.seen, occupied)}});
  }
  return cylinders;
}

}  // namespace

nlohmann::ordered_json tree_json(const octomap::OcTree& map, const dataset::Dataset& data) {
  const LeafCounts leaves = leaf_counts(map);
  nlohmann::ordered_json j{{"occupied_leaves", leaves.occupied}, {"free_leaves", leaves.free}, {"tree_memory_bytes", map.memoryUsage()}};
  if (data.truth) {
    const std::vector<Vec3> truth_o = true_hit_points_o(data);
    const HoleCounts holes = hole_counts(map, truth_o);
    j["true_surface_cells"] = holes.surface_cells;
    j["holes"] = holes.holes;
    j["cylinders"] = cylinders_json(map, data, truth_o);
  }
  return j;
}

nlohmann::ordered_json readings_json(const RayCounts& rays) {
  return {
      {"no_echo", rays.no_echo}, {"too_close", rays.too_close}, {"invalid", rays.invalid}, {"before_navigation", rays.before_navigation}};
}

}  // namespace fovx::cli
