#pragma once
// `fovx demo`: the main job on the built-in default scenario — simulate the meadow overflight, map it
// laser-only with approach C(4) and, for comparison, with plain insertion, and show the results.

#include <filesystem>
#include <iosfwd>
#include <optional>

namespace fovx::cli {

struct DemoRequest {
  std::filesystem::path out_dir = "fovx-demo";
  std::optional<int> scans;  ///< a shorter flight (the tests use one)
  bool quiet = false;        ///< no progress on stderr (--quiet), for every step
};

/// Runs the demo, writes into out_dir and reports on out; returns the exit code.
int run_demo(const DemoRequest& request, std::ostream& out, std::ostream& err);

}  // namespace fovx::cli
