#pragma once
// Writing a result file so that a failure never leaves half of it, nor a changed old one behind.

#include <filesystem>
#include <string>
#include <vector>

namespace fovx {

/// Before file is replaced by a rename: a FileError naming file when it exists and is not a regular file.
/// A rename would put a regular file in the place of a directory, a symbolic link, a device node or a
/// FIFO (as root, -o /dev/null would have replaced /dev/null); fovx replaces only files it could have made.
void require_replaceable_file(const std::filesystem::path& file);

/// A new empty file beside file, file.partial-PID-N, created exclusively (O_EXCL): a file of the
/// user's that happens to bear such a name is never truncated, and two runs never share one. A
/// FileError naming file when it cannot be made.
std::filesystem::path created_partial_file(const std::filesystem::path& file);

/// The bytes into a temporary file beside file (created_partial_file), checked, then renamed over file. A
/// missing directory, a file in the way that is not a regular file (require_replaceable_file), a full
/// disk or a failed rename is a FileError naming file; the old file is then unchanged and no temporary
/// file is left.
void write_file_atomically(const std::filesystem::path& file, const std::string& bytes);

/// Files that appear together (a map, its views and its summary): each is staged, written whole into its
/// temporary file beside its target (created_partial_file) and checked, and commit() renames them over
/// their targets in the order staged. A failure while staging (a full disk) leaves every target as it
/// was; what was staged and not committed is removed when the set goes. A kill during the renames can
/// leave new files beside old ones: stage the one that names the others (the summary) last, so that a
/// reader can tell (docs/outputs.md). Errors are FileErrors naming the target.
class StagedFiles {
public:
  StagedFiles() = default;
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;
  ~StagedFiles();

  void stage(const std::filesystem::path& file, const std::string& bytes);
  void commit();

private:
  struct Staged {
    std::filesystem::path file, partial;
  };
  std::vector<Staged> staged_;
};

}  // namespace fovx
