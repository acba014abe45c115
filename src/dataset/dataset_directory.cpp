#include "dataset/dataset_directory.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/file_error.hpp"
#include "dataset/dataset.hpp"

namespace fovx::dataset {
namespace {

namespace fs = std::filesystem;

const char* const kPartialMarker = ".fovx-partial";
const std::vector<std::string> kDatasetParts{"camera", "laser", "truth", "pictures", files::manifest, files::navigation};

bool is_fovx_dataset(const fs::path& directory) {
  std::ifstream in(directory / files::manifest);
  const nlohmann::json manifest = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  return manifest.is_object() && manifest.contains("format") && manifest["format"] == "fovx-dataset";
}

// Only an empty directory or a fovx dataset (its manifest says so) may be replaced.
void check_replaceable(const fs::path& directory) {
  if (!fs::exists(directory)) return;
  if (!fs::is_directory(directory)) throw FileError(directory, 0, "", "exists and is not a directory");
  if (fs::is_empty(directory) || is_fovx_dataset(directory)) return;
  throw FileError(directory, 0, "", "is neither empty nor a fovx dataset (no manifest.json with \"format\": \"fovx-dataset\"); refusing to write into it");
}

// The new dataset is built beside the old one, in a directory marked as ours so that a run that was
// killed can be cleaned up by the next; the old dataset stays whole until the new one is complete.
fs::path staging_directory(const fs::path& directory) {
  fs::path absolute = fs::absolute(directory).lexically_normal();
  if (!absolute.has_filename()) absolute = absolute.parent_path();  // "DIR/"
  std::string name(1, '.');
  name.append(absolute.filename().string()).append(".fovx-partial");
  const fs::path staging = absolute.parent_path() / name;
  if (fs::exists(staging)) {
    if (!fs::is_directory(staging) || !fs::exists(staging / kPartialMarker)) {
      throw FileError(staging, 0, "", "is in the way of the dataset being written and is not a partial fovx dataset; remove it");
    }
    fs::remove_all(staging);
  }
  fs::create_directories(staging);
  std::ofstream(staging / kPartialMarker) << "a dataset being written by fovx\n";
  return staging;
}

// The staged dataset takes the directory's place, then what else the old directory held moves into it.
// Until the swap the old directory is untouched; a failed swap puts it back.
void replace_with_staged(const fs::path& staging, const fs::path& directory) {
  fs::remove(staging / kPartialMarker);
  if (!fs::exists(directory)) {
    fs::rename(staging, directory);
    return;
  }
  const fs::path old = fs::path(staging).replace_extension(".fovx-replaced");
  fs::remove_all(old);
  fs::rename(directory, old);
  try {
    fs::rename(staging, directory);
  } catch (...) {
    fs::rename(old, directory);
    throw;
  }
  std::vector<fs::path> kept;
  for (const auto& entry : fs::directory_iterator(old)) {
    const std::string name = entry.path().filename().string();
    const bool part = std::find(kDatasetParts.begin(), kDatasetParts.end(), name) != kDatasetParts.end();
    if (!part && !fs::exists(directory / name)) kept.push_back(entry.path());
  }
  for (const fs::path& p : kept) fs::rename(p, directory / p.filename());
  fs::remove_all(old);
}

}  // namespace

void write_dataset_directory(const fs::path& directory, const std::function<void(const fs::path& staging)>& write) {
  check_replaceable(directory);
  const fs::path staging = staging_directory(directory);
  try {
    write(staging);
    replace_with_staged(staging, directory);
  } catch (...) {
    fs::remove_all(staging);
    throw;
  }
}

}  // namespace fovx::dataset
