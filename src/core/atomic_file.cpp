#include "core/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <string>
#include <system_error>
#include <unistd.h>

#include "core/file_error.hpp"

namespace fovx {

void require_replaceable_file(const std::filesystem::path& file) {
  namespace fs = std::filesystem;
  const fs::file_status status = fs::symlink_status(file);
  if (!fs::exists(status) || fs::is_regular_file(status)) return;
  if (fs::is_directory(status)) throw FileError(file, 0, "", "cannot be written: it is a directory");
  throw FileError(file, 0, "", std::string("cannot be written: it is ") +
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
  namespace fs = std::filesystem;
  require_replaceable_file(file);
  const fs::path directory = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (!fs::is_directory(directory)) throw FileError(file, 0, "", "cannot be written: its directory does not exist");
  const fs::path partial = created_partial_file(file);
  std::ofstream out(partial, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  std::error_code renamed;
  if (!out.fail()) fs::rename(partial, file, renamed);
  if (out.fail() || renamed) {
    std::error_code ignored;
    fs::remove(partial, ignored);
    throw FileError(file, 0, "", "cannot be written" + (renamed ? ": " + renamed.message() : std::string()));
  }
}

}  // namespace fovx
