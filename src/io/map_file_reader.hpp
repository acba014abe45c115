#pragma once
// A map file read as `fovx map --view` reads it: checked first (map/map_file_check.hpp), then read by OctoMap's
// own reader with its progress lines kept off stderr.

#include <octomap/OcTree.h>
#include <filesystem>
#include <memory>

#include "fovx/map/map_file_check.hpp"

namespace fovx {

struct MapFile {
  std::unique_ptr<octomap::OcTree> tree;
  MapFileFormat format = MapFileFormat::bt;
  /// A .ot holds every node's log-odds; a .bt only each leaf's state, read back at the clamping bounds.
  bool has_probabilities() const { return format == MapFileFormat::ot; }
};

/// The .bt or .ot map in file (told apart by its first line); a FileError naming the file when the check
/// refuses it or OctoMap cannot read it.
MapFile read_map_file(const std::filesystem::path& file);

}  // namespace fovx
