#pragma once
// The first 12 scans of the default scenario meadow (fixtures/scenarios/meadow.json), with its frames and
// truth, simulated once per test process into a temporary directory removed when the process ends: the
// dataset of the pipeline's tests (ctest runs the cases of a file in parallel processes).

#include <unistd.h>
#include <filesystem>
#include <string>

#include "fovx/sim/simulation.hpp"
#include "support/temp_files.hpp"

namespace fovx::test {

inline const std::filesystem::path& meadow_12_directory() {
  static const TempDir dir("fovx_meadow12_" + std::to_string(getpid()), false);
  static const bool simulated = [] {
    sim::SimulationOptions options;
    options.max_scans = 12;
    sim::simulate_dataset(sim::prepared_scenario(sim::load_scenario(FOVX_SOURCE_DIR "/fixtures/scenarios/meadow.json"), options), options,
                          dir.path);
    return true;
  }();
  (void)simulated;
  return dir.path;
}

}  // namespace fovx::test
