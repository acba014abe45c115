#pragma once
// What `fovx map` writes of a map, shared by the laser-only and the fused map: the tree, its views and
// the parts of its JSON summary that describe one tree.

#include <filesystem>
#include <string>
#include <nlohmann/json.hpp>
#include <octomap/OcTree.h>

#include "dataset/dataset.hpp"
#include "map/dataset_rays.hpp"
#include "map/free_marking_approaches.hpp"

namespace fovx::cli {

/// The peak resident memory of this process so far.
double peak_rss_mib();

nlohmann::ordered_json approach_json(const ApproachConfig& approach);

/// The frame a map file is written in: o itself (NED), or ENU for z-up tools such as octovis and RViz
/// (map/enu_tree.hpp). Views and summaries stay in o.
enum class MapFrame { ned, enu };

/// The summary's "map_frame": what the file's x, y and z are.
std::string map_frame_description(MapFrame frame);

/// Writes .ot (every node's log-odds, OctoMap's full format) or .bt (each leaf's state) in frame,
/// atomically; a FileError naming the file on failure.
void write_map(const octomap::OcTree& map, const std::filesystem::path& file, MapFrame frame = MapFrame::ned);

/// Writes occupancy_views of the map as PNG, atomically; a FileError naming the file on failure.
void write_view(const octomap::OcTree& map, const std::filesystem::path& png);

/// Occupied and free leaves, tree memory and, with truth, the holes among the cells the laser hit.
nlohmann::ordered_json tree_json(const octomap::OcTree& map, const dataset::Dataset& data);

/// The readings skipped, by kind.
nlohmann::ordered_json readings_json(const RayCounts& rays);

}  // namespace fovx::cli
