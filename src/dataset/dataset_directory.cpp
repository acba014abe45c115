#include "dataset/dataset_directory.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/result_directory.hpp"
#include "dataset/dataset.hpp"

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

// A dataset is marked by its manifest; its parts are the same for every dataset.
ResultDirectoryKind dataset_kind() {
  ResultDirectoryKind kind;
  kind.what = "a fovx dataset";
  kind.how_marked = "no manifest.json with \"format\": \"fovx-dataset\"";
  kind.made_by_fovx = is_fovx_dataset;
  kind.own_entries = [](const fs::path&) { return kDatasetParts; };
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
