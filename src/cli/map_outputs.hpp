#pragma once
// What `fovx map` writes of a map, shared by the laser-only and the fused map: the tree, its views and
// the parts of its JSON summary that describe one tree.

#include <octomap/OcTree.h>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "fovx/core/atomic_file.hpp"
#include "fovx/dataset/dataset.hpp"
#include "fovx/map/free_marking_approaches.hpp"
#include "fovx/pipeline/dataset_rays.hpp"

namespace fovx::cli {

/// The peak resident memory of this process so far.
double peak_rss_mib();

nlohmann::ordered_json approach_json(const ApproachParameters& approach);

/// The frame a map file is written in: o itself (NED), or ENU for z-up tools such as octovis and RViz
/// (map/enu_tree.hpp). Views and summaries stay in o.
enum class MapFrame { ned, enu };

/// The summary's "map_frame": what the file's x, y and z are.
std::string map_frame_description(MapFrame frame);

/// What a summary records of the map file it describes, so that a reader can tell it from a summary of
/// another run (docs/outputs.md): the file's name, size and CRC-32 (zlib's).
struct MapFileRecord {
  std::string name;
  std::uintmax_t bytes = 0;
  std::uint32_t crc32 = 0;
};

/// The record of bytes written as file.
MapFileRecord map_file_record(const std::filesystem::path& file, const std::string& bytes);

/// {"name", "bytes", "crc32" (8 hex digits)}.
nlohmann::ordered_json map_file_json(const MapFileRecord& record);

/// Writes .ot (every node's log-odds, OctoMap's full format) or .bt (each leaf's state) in frame,
/// atomically; a FileError naming the file on failure. Returns what its summary records of it.
MapFileRecord write_map(const octomap::OcTree& map, const std::filesystem::path& file, MapFrame frame = MapFrame::ned);

/// As write_map, staged into files (core/atomic_file.hpp) to appear with the others.
MapFileRecord stage_map(StagedFiles& files, const octomap::OcTree& map, const std::filesystem::path& file, MapFrame frame);

/// When the summary beside a map file (same name, .json) records a map file of that name whose size or
/// CRC-32 differ from the file's: a line saying so (a run was stopped between writing the two).
std::optional<std::string> summary_mismatch(const std::filesystem::path& map_file);

/// Writes occupancy_views of the map as PNG, atomically; a FileError naming the file on failure.
void write_view(const octomap::OcTree& map, const std::filesystem::path& png);

/// As write_view, staged into files.
void stage_view(StagedFiles& files, const octomap::OcTree& map, const std::filesystem::path& png);

/// Occupied and free leaves, tree memory and, with truth, the holes among the cells the laser hit.
nlohmann::ordered_json tree_json(const octomap::OcTree& map, const dataset::Dataset& data);

/// The readings skipped, by kind.
nlohmann::ordered_json readings_json(const RayCounts& rays);

}  // namespace fovx::cli
