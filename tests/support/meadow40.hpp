#pragma once
// The first 40 scans of meadow-v1 (fixtures/scenarios/meadow-v1.json, the first simulated meadow, whose
// maps are the fixtures) simulated once per test process into a
// temporary directory, which is removed when the process ends: the dataset of the map fixtures.

#include <unistd.h>
#include <filesystem>
#include <string>

#include "fovx/sim/simulation.hpp"

namespace fovx::test {

class Meadow40Directory {
public:
  Meadow40Directory() : dir_(std::filesystem::temp_directory_path() / ("fovx_meadow40_" + std::to_string(getpid()))) {
    std::filesystem::remove_all(dir_);
    sim::SimulationOptions options;
    options.max_scans = 40;
    sim::simulate_dataset(sim::prepared_scenario(sim::load_scenario(FOVX_SOURCE_DIR "/fixtures/scenarios/meadow-v1.json"), options),
                          options, dir_);
  }
  ~Meadow40Directory() { std::filesystem::remove_all(dir_); }
  Meadow40Directory(const Meadow40Directory&) = delete;
  Meadow40Directory& operator=(const Meadow40Directory&) = delete;
  const std::filesystem::path& path() const { return dir_; }

private:
  std::filesystem::path dir_;
};

inline const std::filesystem::path& meadow_40_directory() {
  static const Meadow40Directory dir;
  return dir.path();
}

}  // namespace fovx::test
