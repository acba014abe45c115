#pragma once
// The output contract for results that are a directory (docs/outputs.md): the new result is built beside
// the old one and takes its place only when complete; only an empty directory or one a fovx run made is
// ever replaced; one run at a time; what a killed run left is finished by the next, never by deleting
// files of the user's. Datasets (dataset/dataset_directory.hpp), validations, fusions, audit sites.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace fovx {

class OutputLock;

/// What makes a directory one result of a kind.
struct ResultDirectoryKind {
  std::string what;        ///< "a fovx dataset", in messages
  std::string how_marked;  ///< "its manifest.json says …", in messages
  /// Whether an existing directory is a complete result of this kind (fovx may replace it).
  std::function<bool(const std::filesystem::path& directory)> made_by_fovx;
  /// The entries of a result of this kind that its run made, as paths relative to it ("camera",
  /// "camera/000001.png"): the rest is the user's and stays, also inside a directory of the run's.
  std::function<std::vector<std::string>(const std::filesystem::path& directory)> own_entries;
  /// Called on the staged result once it is written, before it takes the directory's place (may be
  /// empty: a dataset's manifest is its mark).
  std::function<void(const std::filesystem::path& staging)> seal;
};

/// The kind of result a fovx command writes whole: marked by the file .fovx-result.json (written last
/// into the staged result), which names the command and every entry it made (relative paths).
ResultDirectoryKind marked_result_kind(const std::string& command);

/// A FileError naming directory when it exists and is neither empty nor a result of kind, with the way
/// out (another output): called before a command computes, so that a refusal comes at once.
void check_result_directory(const std::filesystem::path& directory, const ResultDirectoryKind& kind);

/// Calls write(staging) with a fresh directory beside directory, then puts it in directory's place; the
/// entries of the old directory that are not its run's move into the new one. Throws FileError when
/// check_result_directory does or another run holds the output; a failure inside write leaves directory
/// as it was.
void write_result_directory(const std::filesystem::path& directory, const ResultDirectoryKind& kind,
                            const std::function<void(const std::filesystem::path& staging)>& write);

/// A result whose parts are each written whole by commands of their own and whose paths the run prints
/// as it goes (fovx demo), so that it cannot be staged: while the object lives the directory is locked,
/// checked as check_result_directory does, and marked incomplete; complete() marks it complete with the
/// entries the run made (those that were there before and were not the last run's stay the user's).
/// (Its marker names the top-level entries only: it never moves anything.)
class ResultInPlace {
public:
  ResultInPlace(const std::filesystem::path& directory, const std::string& command);
  ~ResultInPlace();
  /// Whether the previous run into the directory made entry (so that this run may remove it).
  bool made_before(const std::string& entry) const;
  void complete();

private:
  std::filesystem::path directory_;
  std::string command_;
  std::vector<std::string> own_before_, users_;
  std::unique_ptr<OutputLock> lock_;
};

/// Every file and directory below directory, relative to it, '/'-separated, sorted.
std::vector<std::string> relative_paths_within(const std::filesystem::path& directory);

/// Beside directory, the hidden sibling ".NAME<suffix>" (the lock, the staging, the old directory
/// during the swap), each made and removed by fovx only.
std::filesystem::path result_sibling(const std::filesystem::path& directory, const char* suffix);

}  // namespace fovx
