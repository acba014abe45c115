#include "fovx/core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <system_error>

#include "fovx/core/file_error.hpp"

namespace fovx {

void require_replaceable_file(const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  const fs::file_status status = fs::symlink_status(file);
  if (!fs::exists(status) || fs::is_regular_file(status)) return;
  if (fs::is_directory(status)) throw FileError(file, 0, "", "cannot be written: it is a directory");
  throw FileError(file, 0, "",
                  std::string("cannot be written: it is ") +
                      (fs::is_symlink(status) ? "a symbolic link" : "not a regular file (a device node, FIFO or socket)") +
                      ", which fovx does not replace; choose another output");
}

std::filesystem::path created_partial_file(const std::filesystem::path& file) {
  // O_EXCL rather than mkstemp, whose files are 0600: a result keeps the mode the user's umask gives.
  static std::atomic<unsigned> counter{0};
  for (;;) {
    const std::string name = file.string() + ".partial-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    const int descriptor = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (descriptor >= 0) {
      ::close(descriptor);
      return name;
    }
    if (errno != EEXIST) {
      throw FileError(file, 0, "", std::string("cannot be written: its temporary file cannot be made: ") + std::strerror(errno));
    }
  }
}

void write_file_atomically(const std::filesystem::path& file, const std::string& bytes) {
  StagedFiles one;
  one.stage(file, bytes);
  one.commit();
}

StagedFiles::~StagedFiles() {
  for (const Staged& s : staged_) {
    std::error_code ignored;
    std::filesystem::remove(s.partial, ignored);
  }
}

void StagedFiles::stage(const std::filesystem::path& file, const std::string& bytes) {
  namespace fs = std::filesystem;
  require_replaceable_file(file);
  const fs::path directory = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (!fs::is_directory(directory)) throw FileError(file, 0, "", "cannot be written: its directory does not exist");
  staged_.push_back(Staged{file, created_partial_file(file)});
  std::ofstream out(staged_.back().partial, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (out.fail()) throw FileError(file, 0, "", "cannot be written");
}

void StagedFiles::commit() {
  while (!staged_.empty()) {
    const Staged s = staged_.front();
    std::error_code renamed;
    std::filesystem::rename(s.partial, s.file, renamed);
    if (renamed) throw FileError(s.file, 0, "", "cannot be written: " + renamed.message());
    staged_.erase(staged_.begin());
  }
}

}  // namespace fovx
