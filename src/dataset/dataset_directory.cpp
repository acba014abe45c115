#include "dataset/dataset_directory.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/file_error.hpp"
#include "core/output_lock.hpp"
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

// Beside directory, the hidden sibling ".NAME<suffix>": the lock, the staging and the old directory
// during the swap, each made and removed by fovx only.
fs::path sibling(const fs::path& directory, const char* suffix) {
  fs::path absolute = fs::absolute(directory).lexically_normal();
  if (!absolute.has_filename()) absolute = absolute.parent_path();  // "DIR/"
  std::string name(1, '.');
  name.append(absolute.filename().string()).append(suffix);
  return absolute.parent_path() / name;
}

bool is_dataset_part(const fs::path& entry) {
  const std::string name = entry.filename().string();
  return std::find(kDatasetParts.begin(), kDatasetParts.end(), name) != kDatasetParts.end();
}

// What else old held than a dataset's parts moves into directory, but what directory has already.
void move_other_files(const fs::path& old, const fs::path& directory) {
  std::vector<fs::path> kept;
  for (const auto& entry : fs::directory_iterator(old)) {
    if (!is_dataset_part(entry.path()) && !fs::exists(fs::symlink_status(directory / entry.path().filename()))) {
      kept.push_back(entry.path());
    }
  }
  for (const fs::path& p : kept) fs::rename(p, directory / p.filename());
}

// The old directory without its dataset's parts, whose other files have all moved: removed as the swap
// removes it. A file of the user's that could not move (its name is taken) keeps it, and is named.
void remove_replaced(const fs::path& old) {
  for (const auto& entry : fs::directory_iterator(old)) {
    if (!is_dataset_part(entry.path())) {
      throw FileError(entry.path(), 0, "", "was moved aside while the dataset was replaced and its name is taken in the new "
                                           "dataset; it is kept here: move it, then run again");
    }
  }
  fs::remove_all(old);
}

// A run killed while it swapped the directories left the old directory aside (".NAME.fovx-replaced"),
// with files of the user's in it: the swap is finished, never by deleting them (issue 38). Killed
// between its two renames, the complete staged dataset (its marker already gone) takes the place, as
// it would have; without one, the old directory returns.
void finish_interrupted_swap(const fs::path& directory) {
  const fs::path old = sibling(directory, ".fovx-replaced");
  if (!fs::exists(old)) return;
  if (!fs::exists(directory)) {
    const fs::path staging = sibling(directory, ".fovx-partial");
    const bool staged = fs::is_directory(staging) && !fs::exists(staging / kPartialMarker) && is_fovx_dataset(staging);
    if (!staged) {
      fs::rename(old, directory);
      return;
    }
    fs::rename(staging, directory);
  }
  move_other_files(old, directory);
  remove_replaced(old);
}

// The new dataset is built beside the old one, in a directory marked as ours so that a run that was
// killed can be cleaned up by the next; the old dataset stays whole until the new one is complete.
fs::path staging_directory(const fs::path& directory) {
  const fs::path staging = sibling(directory, ".fovx-partial");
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
  const fs::path old = sibling(directory, ".fovx-replaced");
  fs::rename(directory, old);
  try {
    fs::rename(staging, directory);
  } catch (...) {
    fs::rename(old, directory);
    throw;
  }
  move_other_files(old, directory);
  remove_replaced(old);
}

}  // namespace

bool lies_in_dataset_part(const fs::path& file, const fs::path& directory) {
  const fs::path relative = fs::weakly_canonical(file).lexically_relative(fs::weakly_canonical(directory));
  return !relative.empty() && *relative.begin() != ".." && is_dataset_part(*relative.begin());
}

void write_dataset_directory(const fs::path& directory, const std::function<void(const fs::path& staging)>& write) {
  const fs::path lock_file = sibling(directory, ".fovx-lock");
  fs::create_directories(lock_file.parent_path());  // as -o a/b/c asks
  const OutputLock lock(lock_file, directory);
  finish_interrupted_swap(directory);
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
