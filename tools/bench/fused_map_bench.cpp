// The real-time factor of fused mapping (ALG-fused-integration) on one core: every scan (the bypass,
// C(4)) and every camera frame of a dataset, split into laser, cooperative (edges and snapshot) and
// competitive (sampling, models, point rays) time, against the laser-only map of the same scans
// measured in the same run; and the trees' memory. Images are decoded before the clock starts: on the
// UAV they arrive as pixels, not PNG files.
//
// Usage: fovx_bench_fused_map [DATASET]   (default: meadow simulated into a temporary directory)

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <opencv2/core.hpp>

#include "bench_cli.hpp"
#include "fovx/io/heap_policy.hpp"
#include "fovx/pipeline/dataset_fusion.hpp"
#include "fusion_dataset.hpp"
#include "simulated_dataset.hpp"

namespace {

using namespace fovx;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  fovx::keep_freed_memory_for_reuse();
  cv::setNumThreads(1);
  std::string dataset_dir;
  CLI::App app{"The real-time factor of fused mapping on one core, against the laser-only map in the same run"};
  app.add_option("dataset", dataset_dir, "Dataset directory (default: meadow simulated into a temporary directory)");
  if (const auto status = bench::parse_failure(app, argc, argv)) return *status;
  const std::filesystem::path dir = dataset_dir.empty() ? bench::simulated_dataset("meadow") : std::filesystem::path(dataset_dir);
  const auto loaded = bench::fusion_dataset(dir, "fovx_bench_fused_map");
  if (!loaded) return 2;
  const dataset::Dataset& data = loaded->data;
  const std::vector<ScanRays>& scans = loaded->scans;
  const std::vector<cv::Mat>& images = loaded->images;
  const InverseSensorModel laser = inverse_model_presets::laser_hit_p08();
  const double duration_s = data.scans.back().t_start_s - data.scans.front().t_start_s + data.manifest.laser.scan_period_s;

  const auto laser_started = Clock::now();
  FreeMarkingMapper laser_only(0.5, approach_preset("C4"), laser);
  for (const ScanRays& scan : scans) laser_only.add_scan(scan);
  const double laser_only_s = seconds_since(laser_started);

  const DatasetFusionInputs inputs{data,
                                   scans,
                                   *loaded->navigation,
                                   Transform<frame::b, frame::c>::from_matrix(data.manifest.T_b_from_c, "T_b_from_c"),
                                   snapshot_parameters_for(laser),
                                   LaserBufferParameters{}};
  FusionModelParameters model;
  model.step_rad = map_sampling_step_rad(0.5, inputs.snapshot.polygon.max_range_m);
  FreeMarkingMapper fused(0.5, approach_preset("C4"), laser);
  const FusedMapStatistics s = fuse_dataset_into_map(
      inputs, FusedMapParameters{laser, model}, [&](const dataset::CameraFrame& f) { return images[static_cast<std::size_t>(f.index)]; },
      fused);
  const FusionTimes& t = s.times;
  const double fused_s = t.laser_s + t.cooperative_s + t.competitive_s;
  const auto frames = static_cast<double>(data.frames.size());
  std::printf("dataset %s: %.2f s of data, %zu scans, %zu frames, %lld point rays\n", dir.c_str(), duration_s, scans.size(),
              data.frames.size(), s.point_rays);
  std::printf("laser-only map (C(4)):      %7.3f s  real-time factor %6.2f\n", laser_only_s, duration_s / laser_only_s);
  std::printf("fused map OT_F:             %7.3f s  real-time factor %6.2f  (%.2f × the laser-only time)\n", fused_s, duration_s / fused_s,
              fused_s / laser_only_s);
  std::printf("  laser (bypass)            %7.3f s\n", t.laser_s);
  std::printf("  cooperative               %7.3f s  %6.2f ms per frame\n", t.cooperative_s, 1e3 * t.cooperative_s / frames);
  std::printf("  competitive               %7.3f s  %6.2f ms per frame\n", t.competitive_s, 1e3 * t.competitive_s / frames);
  const double memory_l = static_cast<double>(laser_only.tree().memoryUsage()), memory_f = static_cast<double>(fused.tree().memoryUsage());
  std::printf("tree memory: laser-only %.0f KiB, fused %.0f KiB (%.2f ×); peak RSS %.0f MiB\n", memory_l / 1024, memory_f / 1024,
              memory_f / memory_l, peak_rss_mib());
  return 0;
}
