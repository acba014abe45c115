#pragma once
// A scenario of fixtures/scenarios/ simulated once into a temporary directory, for the benchmarks that
// need a dataset when none is given.

#include <cstdio>
#include <filesystem>
#include <string>

#include "fovx/sim/simulation.hpp"

namespace fovx::bench {

inline std::filesystem::path simulated_dataset(const std::string& scenario) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("fovx_bench_" + scenario);
  if (!std::filesystem::exists(dir / "manifest.json")) {
    std::printf("simulating %s into %s …\n", scenario.c_str(), dir.c_str());
    const auto s = sim::prepared_scenario(sim::load_scenario(std::string(FOVX_SOURCE_DIR "/fixtures/scenarios/") + scenario + ".json"), {});
    sim::simulate_dataset(s, {}, dir);
  }
  return dir;
}

}  // namespace fovx::bench
