#include "fovx/io/map_file_reader.hpp"

#include <fstream>

#include "fovx/core/file_error.hpp"
#include "fovx/io/stderr_silenced.hpp"

namespace fovx {

namespace fs = std::filesystem;

namespace {

std::unique_ptr<octomap::OcTree> read_bt(const fs::path& file, double resolution_m) {
  auto tree = std::make_unique<octomap::OcTree>(resolution_m);
  const StderrSilenced quiet;
  if (!tree->readBinary(file.string())) return nullptr;
  return tree;
}

// OctoMap's generic reader makes the tree its header names; the check has already required an OcTree.
std::unique_ptr<octomap::OcTree> read_ot(const fs::path& file) {
  std::unique_ptr<octomap::AbstractOcTree> read;
  {
    std::ifstream in(file, std::ios::binary);
    const StderrSilenced quiet;
    read.reset(octomap::AbstractOcTree::read(in));
  }
  if (dynamic_cast<octomap::OcTree*>(read.get()) == nullptr) return nullptr;
  return std::unique_ptr<octomap::OcTree>(static_cast<octomap::OcTree*>(read.release()));
}

}  // namespace

MapFile read_map_file(const fs::path& file) {
  const MapFileSummary checked = checked_map_file(file);
  MapFile map{checked.format == MapFileFormat::ot ? read_ot(file) : read_bt(file, checked.resolution_m), checked.format};
  if (!map.tree) throw FileError(file, 0, "", "cannot be read by OctoMap as a map file");
  return map;
}

}  // namespace fovx
