#include "fovx/core/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <string>

#include "fovx/core/file_error.hpp"

namespace fovx {
namespace {

// Whether the descriptor's file is still the one the path names: a run that held the lock removes the
// file before it lets go, so a lock won on the removed file locks nothing another run would meet.
bool still_named(int descriptor, const std::filesystem::path& file) {
  struct stat held {};
  struct stat named {};
  return ::fstat(descriptor, &held) == 0 && ::stat(file.c_str(), &named) == 0 && held.st_dev == named.st_dev && held.st_ino == named.st_ino;
}

}  // namespace

OutputLock::OutputLock(const std::filesystem::path& lock_file, const std::filesystem::path& output) : lock_file_(lock_file) {
  for (;;) {
    descriptor_ = ::open(lock_file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (descriptor_ < 0) {
      throw FileError(lock_file, 0, "", std::string("cannot be created to lock the output: ") + std::strerror(errno));
    }
    if (::flock(descriptor_, LOCK_EX | LOCK_NB) != 0) {
      ::close(descriptor_);
      throw FileError(output, 0, "",
                      "is being written by another fovx run (it holds " + lock_file.string() + "); wait for it to end, or write elsewhere");
    }
    if (still_named(descriptor_, lock_file)) return;
    ::close(descriptor_);
  }
}

OutputLock::~OutputLock() {
  ::unlink(lock_file_.c_str());
  ::close(descriptor_);
}

}  // namespace fovx
