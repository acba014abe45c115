// The sculpting study of §4.5.2 (Figs. 4.18, 4.21–4.24) as a benchmark: the scenario `sculpting` (a
// vertical cylinder passed by the UAV) mapped with the laser alone and fused with the approximated
// points (their rays with approach C(4), the default), in variants that switch the reductions of η_l
// off (η_d, η(Z), both) and that give the points' rays the plain rule (ERR-4.19). After every exposure it measures, around the cylinder:
//   precision — the share of the occupied cells that lie on the true surface;
//   recall    — the share of the true surface's visible cells that are occupied.
// Cells: leaf cells whose centres lie 0.5 … 5 m above the ground (the ground's cells excluded) and within
// R + 2 m of the axis horizontally; on the surface when the centre is within d_m/√2 of the cylinder's
// mantle; visible when the mantle's outward normal there points to the camera of at least one exposure.
//
// Usage: fovx_bench_sculpting [DATASET] --out OUT_DIR
//   DATASET: a dataset of the scenario sculpting (default: simulated into a temporary directory)
//   OUT_DIR: where sculpting_study.csv goes
// Plot with: /usr/bin/python3 tools/plots/sculpting_study.py OUT_DIR --img-dir docs/img

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bench_cli.hpp"
#include "fovx/pipeline/dataset_fusion.hpp"
#include "fusion_dataset.hpp"
#include "simulated_dataset.hpp"

namespace {

namespace fs = std::filesystem;
using namespace fovx;

// The cylinder of fixtures/scenarios/sculpting.json.
constexpr double kAxisNorth = 22.0, kAxisEast = 0.0, kRadius = 1.5, kHeight = 5.0;
constexpr double kResolution = 0.5;

struct Cell {
  octomap::OcTreeKey key;
  bool surface = false;
  bool visible = false;
};

double horizontal_distance(const octomap::point3d& p) { return std::hypot(p.x() - kAxisNorth, p.y() - kAxisEast); }

// Every leaf cell of the region around the cylinder, with whether it is on the mantle and seen.
std::vector<Cell> region_cells(const std::vector<Vec3>& cameras_o) {
  const octomap::OcTree grid(kResolution);
  std::vector<Cell> cells;
  const double reach = kRadius + 2.0;
  for (double n = kAxisNorth - reach; n <= kAxisNorth + reach; n += kResolution) {
    for (double e = kAxisEast - reach; e <= kAxisEast + reach; e += kResolution) {
      for (double d = -kHeight; d <= -0.5; d += kResolution) {
        const octomap::OcTreeKey key = grid.coordToKey(n + 0.25, e + 0.25, d + 0.25);
        const octomap::point3d c = grid.keyToCoord(key);
        if (horizontal_distance(c) > reach || -c.z() < 0.5 || -c.z() > kHeight) continue;
        Cell cell{key};
        cell.surface = std::abs(horizontal_distance(c) - kRadius) <= kResolution / std::sqrt(2.0);
        const Vec3 normal = Vec3(c.x() - kAxisNorth, c.y() - kAxisEast, 0.0).normalized();
        for (const Vec3& cam : cameras_o) cell.visible = cell.visible || normal.dot(cam - Vec3(c.x(), c.y(), c.z())) > 0.0;
        cells.push_back(cell);
      }
    }
  }
  return cells;
}

struct Scores {
  long long occupied = 0, on_surface = 0, visible = 0, visible_occupied = 0;
  double precision() const { return occupied > 0 ? static_cast<double>(on_surface) / static_cast<double>(occupied) : 0.0; }
  double recall() const { return visible > 0 ? static_cast<double>(visible_occupied) / static_cast<double>(visible) : 0.0; }
};

Scores scores_of(const octomap::OcTree& tree, const std::vector<Cell>& cells) {
  Scores s;
  for (const Cell& c : cells) {
    const octomap::OcTreeNode* node = tree.search(c.key);
    const bool occupied = node != nullptr && tree.isNodeOccupied(node);
    if (c.surface && c.visible) {
      ++s.visible;
      if (occupied) ++s.visible_occupied;
    }
    if (!occupied) continue;
    ++s.occupied;
    if (c.surface) ++s.on_surface;
  }
  return s;
}

struct Variant {
  std::string name;
  bool fused = true;
  FusionModelParameters model;
};

std::vector<Variant> variants() {
  FusionModelParameters full;
  full.step_rad = kResolution / 30.0;
  full.point_rule = FreeMarkingRule::approach_c(approach_preset("C4").c_tolerances);
  FusionModelParameters no_d = full, no_z = full, none = full, plain = full, keep = full;
  keep.point_rule = FreeMarkingRule::approach_c_keeping_occupied(approach_preset("C4").c_tolerances);
  no_d.reduce_by_distance = false;
  no_z.reduce_by_range = false;
  none.reduce_by_distance = none.reduce_by_range = false;
  plain.point_rule = FreeMarkingRule::plain();
  FusionModelParameters plain_none = none;
  plain_none.point_rule = FreeMarkingRule::plain();
  return {{"laser_only", false, full},
          {"fused", true, full},
          {"without_eta_d", true, no_d},
          {"without_eta_z", true, no_z},
          {"without_both", true, none},
          {"plain_points", true, plain},
          {"plain_points_without_both", true, plain_none},
          {"keep_occupied", true, keep}};
}

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  std::string dataset_arg, out_arg;
  CLI::App app{"The sculpting study of §4.5.2: a cylinder mapped laser-only and fused, in variants, scored after every exposure"};
  app.add_option("dataset", dataset_arg, "Dataset directory (default: the sculpting scenario simulated into a temporary directory)");
  app.add_option("--out", out_arg, "Directory for sculpting_study.csv")->required();
  if (const auto status = bench::parse_failure(app, argc, argv)) return *status;
  const fs::path dir = dataset_arg.empty() ? bench::simulated_dataset("sculpting") : fs::path(dataset_arg);
  const fs::path out_dir = out_arg;
  fs::create_directories(out_dir);
  const auto loaded = bench::fusion_dataset(dir, "fovx_bench_sculpting");
  if (!loaded) return 2;
  const dataset::Dataset& data = loaded->data;
  const NavigationHistory& navigation = *loaded->navigation;
  const std::vector<ScanRays>& scans = loaded->scans;
  const InverseSensorModel laser = inverse_model_presets::laser_hit_p08();
  const DatasetFusionInputs inputs{data,
                                   scans,
                                   navigation,
                                   Transform<frame::b, frame::c>::from_matrix(data.manifest.T_b_from_c, "T_b_from_c"),
                                   snapshot_parameters_for(laser),
                                   LaserBufferParameters{}};
  std::vector<Vec3> cameras;
  for (const dataset::CameraFrame& f : data.frames) {
    if (navigation.solution_for(f.t_exposure_s) != nullptr) {
      cameras.push_back(transform_c_from_o_at(navigation, inputs.T_b_from_c, f.t_exposure_s).inverse().translation());
    }
  }
  const std::vector<Cell> cells = region_cells(cameras);
  const auto image_of = [&](const dataset::CameraFrame& f) { return loaded->images[static_cast<std::size_t>(f.index)]; };

  std::ofstream csv(out_dir / "sculpting_study.csv");
  csv << "variant,frame,t_c_s,point_rays,occupied,on_surface,visible_surface,visible_occupied,precision,recall\n";
  std::printf("%-20s %10s %10s %10s %12s %12s\n", "variant", "points", "occupied", "on surface", "precision", "recall");
  for (const Variant& v : variants()) {
    FreeMarkingMapper mapper(kResolution, approach_preset("C4"), laser);
    long long points = 0;
    const auto observe = [&](const dataset::CameraFrame& f, const ExposureSnapshot&, const SnapshotRays& rays, const OccupancyMap& map) {
      points += static_cast<long long>(rays.rays.size());
      const Scores s = scores_of(map.tree(), cells);
      csv << v.name << "," << f.index << "," << f.t_exposure_s << "," << points << "," << s.occupied << "," << s.on_surface << ","
          << s.visible << "," << s.visible_occupied << "," << s.precision() << "," << s.recall() << "\n";
    };
    if (v.fused) {
      fuse_dataset_into_map(inputs, FusedMapParameters{laser, v.model}, image_of, mapper, FusionObservers{observe, {}});
    } else {
      // The laser alone, scored at the same exposure times: scans complete by t_c are in the map.
      std::size_t next = 0;
      for (const dataset::CameraFrame& f : data.frames) {
        while (next < scans.size() && scans[next].t_end_s <= f.t_exposure_s) mapper.add_scan(scans[next++]);
        observe(f, {}, {}, mapper.map());
      }
    }
    const Scores s = scores_of(mapper.tree(), cells);
    std::printf("%-20s %10lld %10lld %10lld %12.3f %12.3f\n", v.name.c_str(), points, s.occupied, s.on_surface, s.precision(), s.recall());
  }
  csv.close();
  std::printf("visible surface cells: %lld; wrote %s\n", scores_of(octomap::OcTree(kResolution), cells).visible,
              (out_dir / "sculpting_study.csv").c_str());
  return csv.fail() ? 1 : 0;
}
