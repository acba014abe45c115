#pragma once
// A whole simulated recording (docs/simulator.md): scans, exposures and navigation solutions of a
// scenario, written as a dataset (docs/dataset.md) with its truth/ part. The same scenario and seed give
// byte-identical files, whatever the number of threads.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "fovx/dataset/dataset.hpp"
#include "fovx/sim/scenario.hpp"

namespace fovx::sim {

struct SimulationOptions {
  std::optional<std::uint64_t> seed;  ///< replaces the scenario's
  std::optional<int> max_scans;       ///< keep the first K scans (and the frames and solutions up to them)
  unsigned threads = 0;               ///< 0: as many as the machine has
  std::optional<int> picture_frame;   ///< also write pictures/ for this frame
};

/// Reports progress: what is being done, how much of it is done.
using Progress = std::function<void(const std::string& stage, int done, int total)>;

struct SimulationSummary {
  int scans = 0;
  int frames = 0;
  int navigation_solutions = 0;
  std::uint64_t seed = 0;
  std::vector<std::filesystem::path> pictures;
};

/// The scenario with its seed applied, its target views drawn and its length cut to max_scans.
Scenario prepared_scenario(const Scenario& scenario, const SimulationOptions& options);

/// The scans of a prepared scenario, each with its own noise stream (derived_seed(seed, 1, k)).
std::vector<SimulatedScan> simulate_scans(const Scenario& prepared, unsigned threads, const Progress& progress = {});

/// Simulates a prepared scenario into directory (created; existing dataset files are replaced).
SimulationSummary simulate_dataset(const Scenario& prepared, const SimulationOptions& options, const std::filesystem::path& directory,
                                   const Progress& progress = {});

}  // namespace fovx::sim
