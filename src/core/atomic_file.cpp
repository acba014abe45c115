#include "core/atomic_file.hpp"

#include <fstream>
#include <system_error>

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

void write_file_atomically(const std::filesystem::path& file, const std::string& bytes) {
  namespace fs = std::filesystem;
  require_replaceable_file(file);
  const fs::path directory = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (!fs::is_directory(directory)) throw FileError(file, 0, "", "cannot be written: its directory does not exist");
  fs::path partial = file;
  partial += ".partial";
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
