#pragma once
// A test's own directory under the system's temporary directory, and a file's bytes: for the tests that
// write datasets, bags and result files.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fovx::test {

/// temp/NAME, removed when made and when the test ends; created empty unless created is false (for a
/// writer that must make it itself).
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name, bool created = true) : path(std::filesystem::temp_directory_path() / name) {
    std::filesystem::remove_all(path);
    if (created) std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

inline std::string bytes_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace fovx::test
