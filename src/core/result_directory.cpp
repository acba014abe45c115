#include "fovx/core/result_directory.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "fovx/core/atomic_file.hpp"
#include "fovx/core/file_error.hpp"
#include "fovx/core/output_lock.hpp"

namespace fovx {
namespace {

namespace fs = std::filesystem;

const char* const kPartialMarker = ".fovx-partial";
const char* const kResultMarker = ".fovx-result.json";

std::vector<std::string> entry_names(const fs::path& directory) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(directory)) names.push_back(entry.path().filename().string());
  return names;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

std::vector<std::string> relative_paths_within(const fs::path& directory) {
  std::vector<std::string> paths;
  for (const auto& entry : fs::recursive_directory_iterator(directory)) {
    paths.push_back(entry.path().lexically_relative(directory).generic_string());
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

namespace {

// The entries of old that are the user's, as paths relative to old: an entry the run made (own, exact
// relative paths of files and directories) is not, but a directory it made is searched for the user's
// files inside it (a note in a dataset's camera/).
void collect_users_entries(const fs::path& old, const fs::path& relative, const std::vector<std::string>& own,
                           std::vector<fs::path>& users) {
  for (const auto& entry : fs::directory_iterator(old / relative)) {
    const fs::path name = relative / entry.path().filename();
    if (!contains(own, name.generic_string())) {
      users.push_back(name);
    } else if (fs::is_directory(fs::symlink_status(entry.path()))) {
      collect_users_entries(old, name, own, users);
    }
  }
}

std::vector<fs::path> users_entries(const fs::path& old, const ResultDirectoryKind& kind) {
  std::vector<fs::path> users;
  collect_users_entries(old, {}, kind.own_entries(old), users);
  return users;
}

// What else old held than its run's entries moves to the same place in directory, but where directory
// has something already.
void move_other_entries(const fs::path& old, const fs::path& directory, const ResultDirectoryKind& kind) {
  for (const fs::path& relative : users_entries(old, kind)) {
    const fs::path target = directory / relative;
    if (fs::exists(fs::symlink_status(target))) continue;
    fs::create_directories(target.parent_path());
    fs::rename(old / relative, target);
  }
}

// The old directory without its run's entries, whose other entries have all moved: removed as the swap
// removes it. An entry of the user's that could not move (its name is taken) keeps it, and is named.
void remove_replaced(const fs::path& old, const ResultDirectoryKind& kind) {
  const std::vector<fs::path> left = users_entries(old, kind);
  if (!left.empty()) {
    throw FileError(old / left.front(), 0, "",
                    "was moved aside while " + kind.what +
                        " was replaced and its name is taken in the new "
                        "one; it is kept here: move it, then run again");
  }
  fs::remove_all(old);
}

// A run killed while it swapped the directories left the old directory aside (".NAME.fovx-replaced"),
// with files of the user's in it: the swap is finished, never by deleting them. Killed
// between its two renames, the complete staged result (its marker already gone) takes the place, as it
// would have; without one, the old directory returns.
void finish_interrupted_swap(const fs::path& directory, const ResultDirectoryKind& kind) {
  const fs::path old = result_sibling(directory, ".fovx-replaced");
  if (!fs::exists(old)) return;
  if (!fs::exists(directory)) {
    const fs::path staging = result_sibling(directory, ".fovx-partial");
    const bool staged = fs::is_directory(staging) && !fs::exists(staging / kPartialMarker) && kind.made_by_fovx(staging);
    if (!staged) {
      fs::rename(old, directory);
      return;
    }
    fs::rename(staging, directory);
  }
  move_other_entries(old, directory, kind);
  remove_replaced(old, kind);
}

// The new result is built beside the old one, in a directory marked as ours so that a run that was
// killed can be cleaned up by the next; the old result stays whole until the new one is complete.
fs::path staging_directory(const fs::path& directory, const ResultDirectoryKind& kind) {
  const fs::path staging = result_sibling(directory, ".fovx-partial");
  if (fs::exists(staging)) {
    if (!fs::is_directory(staging) || !fs::exists(staging / kPartialMarker)) {
      throw FileError(staging, 0, "",
                      "is in the way of " + kind.what + " being written and is not a staging directory of fovx's; remove it");
    }
    fs::remove_all(staging);
  }
  fs::create_directories(staging);
  std::ofstream(staging / kPartialMarker) << "a result being written by fovx\n";
  return staging;
}

// The staged result takes the directory's place, then what else the old directory held moves into it.
// Until the swap the old directory is untouched; a failed swap puts it back.
void replace_with_staged(const fs::path& staging, const fs::path& directory, const ResultDirectoryKind& kind) {
  fs::remove(staging / kPartialMarker);
  if (!fs::exists(directory)) {
    fs::rename(staging, directory);
    return;
  }
  const fs::path old = result_sibling(directory, ".fovx-replaced");
  fs::rename(directory, old);
  try {
    fs::rename(staging, directory);
  } catch (...) {
    fs::rename(old, directory);
    throw;
  }
  move_other_entries(old, directory, kind);
  remove_replaced(old, kind);
}

nlohmann::json result_marker(const fs::path& directory) {
  std::ifstream in(directory / kResultMarker);
  return nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
}

bool marks_command(const nlohmann::json& marker, const std::string& command) {
  return marker.is_object() && marker.value("format", "") == "fovx-result" && marker.value("command", "") == command &&
         marker.contains("entries") && marker["entries"].is_array();
}

// The marker: the command, whether its result is complete, and the entries it made, sorted.
void write_marker(const fs::path& directory, const std::string& command, bool complete, std::vector<std::string> entries) {
  if (!contains(entries, kResultMarker)) entries.push_back(kResultMarker);
  std::sort(entries.begin(), entries.end());
  const nlohmann::ordered_json marker{{"format", "fovx-result"}, {"command", command}, {"complete", complete}, {"entries", entries}};
  write_file_atomically(directory / kResultMarker, marker.dump(2) + "\n");
}

// Written last into the staged result: everything in it is the run's, but the staging's own marker.
void write_result_marker(const fs::path& staging, const std::string& command) {
  std::vector<std::string> entries = relative_paths_within(staging);
  entries.erase(std::remove(entries.begin(), entries.end(), kPartialMarker), entries.end());
  write_marker(staging, command, true, entries);
}

}  // namespace

fs::path result_sibling(const fs::path& directory, const char* suffix) {
  fs::path absolute = fs::absolute(directory).lexically_normal();
  if (!absolute.has_filename()) absolute = absolute.parent_path();  // "DIR/"
  std::string name(1, '.');
  name.append(absolute.filename().string()).append(suffix);
  return absolute.parent_path() / name;
}

ResultDirectoryKind marked_result_kind(const std::string& command) {
  ResultDirectoryKind kind;
  kind.what = "the result of " + command;
  kind.how_marked = std::string("no ") + kResultMarker + " naming \"" + command + "\"";
  kind.made_by_fovx = [command](const fs::path& directory) { return marks_command(result_marker(directory), command); };
  kind.own_entries = [command](const fs::path& directory) {
    const nlohmann::json marker = result_marker(directory);
    std::vector<std::string> own;
    if (!marks_command(marker, command)) return own;
    for (const auto& entry : marker["entries"]) {
      if (entry.is_string()) own.push_back(entry.get<std::string>());
    }
    return own;
  };
  kind.seal = [command](const fs::path& staging) { write_result_marker(staging, command); };
  return kind;
}

void check_result_directory(const fs::path& directory, const ResultDirectoryKind& kind) {
  if (!fs::exists(fs::symlink_status(directory))) return;
  if (fs::is_symlink(fs::symlink_status(directory))) {
    throw FileError(directory, 0, "", "is a symbolic link, which fovx does not replace; give another output");
  }
  if (!fs::is_directory(directory)) throw FileError(directory, 0, "", "exists and is not a directory; give another output");
  if (fs::is_empty(directory) || kind.made_by_fovx(directory)) return;
  throw FileError(directory, 0, "",
                  "is neither empty nor " + kind.what + " (" + kind.how_marked +
                      "); refusing to write into it: give another output, or an empty directory");
}

namespace {

// A file of the staged result named as it will be in the result: the staging directory .DIR.fovx-partial
// is one the user never sees.
FileError named_in_result(const FileError& e, const fs::path& staging, const fs::path& directory) {
  const fs::path relative = e.file().lexically_relative(staging);
  if (relative.empty() || *relative.begin() == "..") return e;
  return FileError(directory / relative, e.line(), e.field(), e.reason());
}

}  // namespace

void write_result_directory(const fs::path& directory, const ResultDirectoryKind& kind,
                            const std::function<void(const fs::path& staging)>& write) {
  const fs::path lock_file = result_sibling(directory, ".fovx-lock");
  fs::create_directories(lock_file.parent_path());  // as -o a/b/c asks
  const OutputLock lock(lock_file, directory);
  finish_interrupted_swap(directory, kind);
  check_result_directory(directory, kind);
  const fs::path staging = staging_directory(directory, kind);
  try {
    write(staging);
    if (kind.seal) kind.seal(staging);
    replace_with_staged(staging, directory, kind);
  } catch (const FileError& e) {
    fs::remove_all(staging);
    throw named_in_result(e, staging, directory);
  } catch (...) {
    fs::remove_all(staging);
    throw;
  }
}

ResultInPlace::ResultInPlace(const fs::path& directory, const std::string& command) : directory_(directory), command_(command) {
  const fs::path lock_file = result_sibling(directory, ".fovx-lock");
  fs::create_directories(lock_file.parent_path());
  lock_ = std::make_unique<OutputLock>(lock_file, directory);
  const ResultDirectoryKind kind = marked_result_kind(command);
  check_result_directory(directory, kind);
  fs::create_directories(directory);
  own_before_ = kind.own_entries(directory);
  for (const std::string& name : entry_names(directory)) {
    if (!contains(own_before_, name)) users_.push_back(name);
  }
  write_marker(directory, command, false, own_before_);
}

ResultInPlace::~ResultInPlace() = default;

bool ResultInPlace::made_before(const std::string& entry) const { return contains(own_before_, entry); }

void ResultInPlace::complete() {
  std::vector<std::string> made;
  for (const std::string& name : entry_names(directory_)) {
    if (!contains(users_, name)) made.push_back(name);
  }
  write_marker(directory_, command_, true, made);
}

}  // namespace fovx
