#pragma once
// One run at a time into an output: a lock that a second run meets at once instead of sharing the first
// run's temporary files (two runs of simulate into one -o would break the result).

#include <filesystem>

namespace fovx {

/// An exclusive flock(2) on lock_file, created if absent, held while the object lives; the file is
/// removed before the lock is released. A lock another process holds is a FileError naming output (the
/// thing being written) and lock_file at once, without waiting. A lock file a killed run left behind
/// holds no lock and is taken over.
class OutputLock {
public:
  OutputLock(const std::filesystem::path& lock_file, const std::filesystem::path& output);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

private:
  std::filesystem::path lock_file_;
  int descriptor_ = -1;
};

}  // namespace fovx
