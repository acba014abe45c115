// The study of §3.2.5 (Fig. 3.19) as a benchmark: laser-only mapping of meadow with plain, A(3), B(4)
// and C(4) (or every preset with --all), one core. Per scan it records the cell updates ("inserts"),
// the time and the tree's memory; at the end the occupied and free leaves and the holes against the
// simulator's truth, and for each vertical cylinder of the scene (meadow's goal posts) how many of the
// cells holding a true hit on it stay occupied (the cells touching the ground left out: they count for
// the ground). Ratios are measured in this run: time C(4)/plain and B(4)/C(4).
//
// Usage: fovx_bench_free_marking [--all] [DATASET] --out OUT_DIR
//   DATASET: a dataset directory (default: meadow simulated into a temporary directory)
//   OUT_DIR: where free_marking_study.csv and free_marking_summary.csv go
// Plot with: /usr/bin/python3 tools/plots/free_marking_study.py OUT_DIR --img-dir docs/img

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "bench_cli.hpp"
#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/map/free_marking_approaches.hpp"
#include "fovx/map/map_measures.hpp"
#include "fovx/pipeline/cylinder_cells.hpp"
#include "fovx/pipeline/dataset_rays.hpp"
#include "fovx/sim/scenario.hpp"
#include "simulated_dataset.hpp"

namespace {

namespace fs = std::filesystem;
using namespace fovx;

struct Result {
  double seconds = 0.0;
  long long updates = 0;
  LeafCounts leaves;
  HoleCounts holes;
  std::size_t memory_bytes = 0;
  std::vector<long long> cylinder_cells_occupied;
};

}  // namespace

int main(int argc, char** argv) {
  bool all = false;
  std::string dataset_arg, out_arg;
  CLI::App app{"The study of §3.2.5 (Fig. 3.19): laser-only mapping with plain, A(3), B(4) and C(4), one core"};
  app.add_flag("--all", all, "Every preset of Table 3.1");
  app.add_option("dataset", dataset_arg, "Dataset directory (default: meadow simulated into a temporary directory)");
  app.add_option("--out", out_arg, "Directory for free_marking_study.csv and free_marking_summary.csv")->required();
  if (const auto status = bench::parse_failure(app, argc, argv)) return *status;
  const fs::path dataset_dir = dataset_arg.empty() ? bench::simulated_dataset("meadow") : fs::path(dataset_arg);
  const fs::path out_dir = out_arg;
  fs::create_directories(out_dir);
  dataset::DatasetReport report;
  const auto data = dataset::read_dataset(dataset_dir, report);
  if (!report.ok() || data.scans.empty()) {
    std::fprintf(stderr, "%s: not a usable dataset\n", dataset_dir.c_str());
    return 2;
  }
  RayCounts counts;
  const auto scans = dataset_scan_rays(data, counts);
  const auto truth = true_hit_points_o(data);
  const std::vector<CylinderCells> cylinders =
      data.truth ? seen_cylinder_cells(sim::load_scene(data.truth->scene_file), truth, 0.5) : std::vector<CylinderCells>{};
  const std::vector<std::string> presets = all ? approach_preset_names() : std::vector<std::string>{"plain", "A3", "B4", "C4"};

  std::ofstream per_scan(out_dir / "free_marking_study.csv");
  per_scan << "approach,scan,updates,milliseconds,tree_memory_bytes\n";
  std::map<std::string, Result> results;
  for (const std::string& preset : presets) {
    FreeMarkingMapper mapper(0.5, approach_preset(preset), inverse_model_presets::laser_hit_p08());
    Result& r = results[preset];
    for (std::size_t k = 0; k < scans.size(); ++k) {
      const long long before = mapper.statistics().cell_updates;
      const auto start = std::chrono::steady_clock::now();
      mapper.add_scan(scans[k]);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      r.seconds += ms / 1000.0;
      per_scan << preset << "," << k << "," << mapper.statistics().cell_updates - before << "," << ms << "," << mapper.tree().memoryUsage()
               << "\n";
    }
    const auto map = mapper.map_at_resolution();
    r.updates = mapper.statistics().cell_updates;
    r.leaves = leaf_counts(*map);
    r.holes = hole_counts(*map, truth);
    r.memory_bytes = mapper.tree().memoryUsage();
    const OccupiedCells occupied = occupied_cells(*map);
    for (const CylinderCells& c : cylinders) r.cylinder_cells_occupied.push_back(occupied_count(c.seen, occupied));
    std::printf("%-7s %7.2f s  %10lld updates  %6lld occupied  %6lld free  %5lld holes of %lld  %8.1f KiB", preset.c_str(), r.seconds,
                r.updates, r.leaves.occupied, r.leaves.free, r.holes.holes, r.holes.surface_cells,
                static_cast<double>(r.memory_bytes) / 1024.0);
    for (std::size_t k = 0; k < cylinders.size(); ++k) {
      std::printf("  cylinder %zu: %lld of %lld", k + 1, r.cylinder_cells_occupied[k], cylinders[k].seen.count());
    }
    std::printf("\n");
  }
  std::ofstream summary(out_dir / "free_marking_summary.csv");
  summary << "approach,seconds,updates,occupied_leaves,free_leaves,holes,surface_cells,tree_memory_bytes";
  for (std::size_t k = 0; k < cylinders.size(); ++k) summary << ",cylinder" << k + 1 << "_occupied,cylinder" << k + 1 << "_seen";
  summary << "\n";
  for (const auto& [preset, r] : results) {
    summary << preset << "," << r.seconds << "," << r.updates << "," << r.leaves.occupied << "," << r.leaves.free << "," << r.holes.holes
            << "," << r.holes.surface_cells << "," << r.memory_bytes;
    for (std::size_t k = 0; k < cylinders.size(); ++k) summary << "," << r.cylinder_cells_occupied[k] << "," << cylinders[k].seen.count();
    summary << "\n";
  }
  const double duration = data.scans.back().t_start_s - data.scans.front().t_start_s + data.manifest.laser.scan_period_s;
  const auto& plain = results.at("plain");
  const auto& c4 = results.at("C4");
  const auto& b4 = results.at("B4");
  std::printf("ratios: time C4/plain %.2f, B4/C4 %.2f; updates B4/C4 %.1f; free leaves B4/C4 %.2f, occupied B4/C4 %.2f\n",
              c4.seconds / plain.seconds, b4.seconds / c4.seconds, static_cast<double>(b4.updates) / static_cast<double>(c4.updates),
              static_cast<double>(b4.leaves.free) / static_cast<double>(c4.leaves.free),
              static_cast<double>(b4.leaves.occupied) / static_cast<double>(c4.leaves.occupied));
  std::printf("real-time factor of C4 on one core: %.1f (%.2f s for %.2f s of data; %lld rays, %lld no-echo readings skipped)\n",
              duration / c4.seconds, c4.seconds, duration, counts.used, counts.no_echo);
  std::printf("wrote %s and %s\n", (out_dir / "free_marking_study.csv").c_str(), (out_dir / "free_marking_summary.csv").c_str());
  return 0;
}
