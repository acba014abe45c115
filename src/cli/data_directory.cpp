#include "fovx/cli/data_directory.hpp"

#include <system_error>

namespace fovx::cli {

namespace fs = std::filesystem;

fs::path data_directory() {
  std::error_code error;
  const fs::path binary = fs::read_symlink("/proc/self/exe", error);
  if (error) return {};
  return binary.parent_path().parent_path() / "share" / "fovx";
}

fs::path scenario_directory() { return data_directory() / "scenarios"; }

fs::path default_trace_root() {
  const fs::path source = data_directory() / "source";
  std::error_code error;
  return fs::is_directory(source, error) ? fs::canonical(source, error) : fs::path{};
}

}  // namespace fovx::cli
