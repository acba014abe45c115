// The edge-hit experiment of §3.1.3 (Figs. 3.4 and 3.6) on the simulator's extent scenario: the width of
// a 0.5 m plate measured by its range flanks d(D0, D1) and by its intensities d(U0, U1), for black, white
// and reflective plates from 1 to 10 m (four views per distance, the scanner turned by quarter beam
// steps). Not a test: it measures and prints; the [finding] tests in tests/sim/extent_findings_test.cpp
// check the thesis's statements on the same measurement.
//
// Usage: fovx_bench_edge_hits --out DIR
// Writes DIR/edge_hits.csv: material, distance_m, views, mean width error by ranges and by intensities (m).
// Plot with: /usr/bin/python3 tools/plots/edge_hits.py DIR --img-dir docs/img
// Timing: the measurement against the simulation of the scans it measures, both in this run.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <utility>

#include "bench_cli.hpp"
#include "fovx/sim/extent_study.hpp"
#include "fovx/sim/simulation.hpp"

namespace {

using namespace fovx::sim;

double seconds_of(const std::function<void()>& work) {
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Sums {
  int views = 0;
  double by_range_m = 0.0, by_intensity_m = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  std::string out_arg;
  CLI::App app{"The edge-hit experiment of §3.1.3 (Figs. 3.4, 3.6) on the extent scenario"};
  app.add_option("--out", out_arg, "Directory for edge_hits.csv")->required();
  if (const auto status = fovx::bench::parse_failure(app, argc, argv)) return *status;
  const std::filesystem::path out = out_arg;
  const Scenario s = prepared_scenario(load_scenario(FOVX_SOURCE_DIR "/fixtures/scenarios/extent.json"), {});
  std::vector<SimulatedScan> scans;
  const double simulation_s = seconds_of([&] {
    scans = simulate_scans(
        s, 0, [](const std::string& stage, int done, int total) { std::fprintf(stderr, "\r%s %d/%d", stage.c_str(), done, total); });
  });
  std::fprintf(stderr, "\n");
  std::vector<ExtentMeasurement> measurements;
  const double measuring_s = seconds_of([&] { measurements = extent_measurements(s, scans); });
  std::map<std::pair<std::string, double>, Sums> by_plate;
  for (const ExtentMeasurement& m : measurements) {
    Sums& sum = by_plate[{m.material, std::round(m.distance_m)}];
    ++sum.views;
    sum.by_range_m += m.by_range_m - m.true_width_m;
    sum.by_intensity_m += m.by_intensity_m - m.true_width_m;
  }
  std::filesystem::create_directories(out);
  std::ofstream csv(out / "edge_hits.csv");
  csv << "material,distance_m,views,range_width_error_m,intensity_width_error_m\n";
  std::printf("%-16s %10s %6s %22s %26s\n", "material", "distance", "views", "d(D0,D1) - truth [cm]", "d(U0,U1) - truth [cm]");
  for (const auto& [key, sum] : by_plate) {
    const double range_error = sum.by_range_m / sum.views, intensity_error = sum.by_intensity_m / sum.views;
    csv << key.first << "," << key.second << "," << sum.views << "," << range_error << "," << intensity_error << "\n";
    std::printf("%-16s %8.0f m %6d %22.1f %26.1f\n", key.first.c_str(), key.second, sum.views, 100 * range_error, 100 * intensity_error);
  }
  std::printf("%zu scans simulated in %.2f s, measured in %.4f s (%.5f of the simulation); wrote %s\n", scans.size(), simulation_s,
              measuring_s, measuring_s / simulation_s, (out / "edge_hits.csv").c_str());
  return 0;
}
