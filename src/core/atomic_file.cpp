#include "core/atomic_file.hpp"

#include <fstream>
#include <system_error>

#include "core/file_error.hpp"

namespace fovx {

void write_file_atomically(const std::filesystem::path& file, const std::string& bytes) {
  namespace fs = std::filesystem;
  if (fs::is_directory(file)) throw FileError(file, 0, "", "cannot be written: it is a directory");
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
