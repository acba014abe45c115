#include "fovx/dataset/dataset_directory.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fovx/core/result_directory.hpp"
#include "fovx/dataset/dataset.hpp"

namespace fovx::dataset {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kDatasetParts{"camera", "laser", "truth", "pictures", files::manifest, files::navigation};

bool is_fovx_dataset(const fs::path& directory) {
  std::ifstream in(directory / files::manifest);
  const nlohmann::json manifest = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  return manifest.is_object() && manifest.contains("format") && manifest["format"] == "fovx-dataset";
}

bool is_dataset_part(const fs::path& entry) {
  const std::string name = entry.filename().string();
  return std::find(kDatasetParts.begin(), kDatasetParts.end(), name) != kDatasetParts.end();
}

// Everything in the parts of the dataset at directory: what a dataset written before the marker (which
// names each file its run made) is taken to be.
std::vector<std::string> part_paths(const fs::path& directory) {
  std::vector<std::string> paths;
  for (const std::string& part : kDatasetParts) {
    const fs::path p = directory / part;
    if (!fs::exists(fs::symlink_status(p))) continue;
    paths.push_back(part);
    if (!fs::is_directory(fs::symlink_status(p))) continue;
    for (const std::string& inside : relative_paths_within(p)) paths.push_back(part + "/" + inside);
  }
  return paths;
}

// A dataset is recognised by its manifest; the marker of the result directories lists the files its run
// wrote, so that a file of the user's inside camera/ survives a rewrite.
ResultDirectoryKind dataset_kind() {
  ResultDirectoryKind kind = marked_result_kind("fovx dataset");
  kind.what = "a fovx dataset";
  kind.how_marked = "no manifest.json with \"format\": \"fovx-dataset\"";
  kind.made_by_fovx = is_fovx_dataset;
  kind.own_entries = [marked = kind.own_entries](const fs::path& directory) {
    std::vector<std::string> own = marked(directory);
    return own.empty() ? part_paths(directory) : own;
  };
  return kind;
}

}  // namespace

bool lies_in_dataset_part(const fs::path& file, const fs::path& directory) {
  const fs::path relative = fs::weakly_canonical(file).lexically_relative(fs::weakly_canonical(directory));
  return !relative.empty() && *relative.begin() != ".." && is_dataset_part(*relative.begin());
}

void write_dataset_directory(const fs::path& directory, const std::function<void(const fs::path& staging)>& write) {
  write_result_directory(directory, dataset_kind(), write);
}

}  // namespace fovx::dataset
