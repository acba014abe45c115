// Benchmark of the simulator on the meadow scenario (646 scans, 485 frames): the whole dataset written
// with all cores, against the same run on one core measured in the same process (the baseline), and the
// laser part alone. Not a test: it measures and prints. The simulator's budget is 60 s on two cores.
//
// Usage: fovx_bench_simulate [scans]   (default: the whole scenario). Writes into a temporary directory.

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>

#include "bench_cli.hpp"
#include "fovx/sim/simulation.hpp"

namespace {

namespace fs = std::filesystem;
using namespace fovx::sim;

double seconds_of(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  SimulationOptions options;
  int max_scans = 0;
  CLI::App app{"Simulating meadow on one core and on all, into a temporary directory"};
  auto* scans = app.add_option("scans", max_scans, "Only the first K scans (default: the whole scenario)")->check(CLI::PositiveNumber);
  if (const auto status = fovx::bench::parse_failure(app, argc, argv)) return *status;
  if (*scans) options.max_scans = max_scans;
  const Scenario scenario = prepared_scenario(load_scenario(FOVX_SOURCE_DIR "/fixtures/scenarios/meadow.json"), options);
  const fs::path dir = fs::temp_directory_path() / "fovx_bench_simulate";
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  SimulationSummary summary;
  options.threads = cores;
  const double all_cores = seconds_of([&] { summary = simulate_dataset(scenario, options, dir); });
  options.threads = 1;
  const double one_core = seconds_of([&] { simulate_dataset(scenario, options, dir); });
  const double laser_one_core = seconds_of([&] { simulate_scans(scenario, 1); });
  fs::remove_all(dir);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("meadow: %d scans, %d frames, %d navigation solutions\n", summary.scans, summary.frames, summary.navigation_solutions);
  std::printf("  whole dataset, %u threads: %.1f s (budget 60 s: %.2f of it)\n", cores, all_cores, all_cores / 60.0);
  std::printf("  whole dataset, 1 thread (baseline): %.1f s; speed-up %.2f\n", one_core, one_core / all_cores);
  std::printf("  laser scans alone, 1 thread: %.1f s (%.2f of the baseline)\n", laser_one_core, laser_one_core / one_core);
  std::printf("  peak resident memory: %.0f MiB\n", static_cast<double>(usage.ru_maxrss) / 1024.0);
  return 0;
}
