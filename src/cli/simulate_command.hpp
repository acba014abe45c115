#pragma once
// `fovx simulate SCENARIO -o DIR` and `fovx dataset check DIR`.

#include <filesystem>
#include <iosfwd>
#include <string>

#include "fovx/sim/simulation.hpp"

namespace fovx::cli {

struct SimulateRequest {
  std::string scenario;                ///< a name under scenario_dir or a path to a scenario file
  std::filesystem::path scenario_dir;  ///< empty: the tool's own (cli/data_directory.hpp)
  std::string output_dir;
  sim::SimulationOptions options;
  bool quiet = false;  ///< no progress on stderr (--quiet)
};

/// Simulates, writes the dataset, checks it and prints a summary; progress goes to err on a terminal.
int run_simulate(const SimulateRequest& request, std::ostream& out, std::ostream& err);

/// Checks a dataset directory; prints every problem (file:line: field: reason) and a summary.
int run_dataset_check(const std::string& directory, std::ostream& out, std::ostream& err);

}  // namespace fovx::cli
