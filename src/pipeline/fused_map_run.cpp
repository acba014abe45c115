#include "fovx/pipeline/fused_map_run.hpp"

#include <chrono>

namespace fovx {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

FusedMapRun fused_map_run(const FusionRunInputs& setup, bool clamping, const StageProgress& progress) {
  FusedMapRun run;
  const auto laser_started = Clock::now();
  FreeMarkingMapper laser_only(setup.resolution_m, setup.approach, setup.laser, clamping);
  for (const ScanRays& scan : setup.scans) laser_only.add_scan(scan);
  run.laser_only_s = seconds_since(laser_started);

  FreeMarkingMapper fused(setup.resolution_m, setup.approach, setup.laser, clamping);
  const auto frames = static_cast<long long>(setup.data.frames.size());
  long long done = 0;
  const auto after_exposure = [&](const dataset::CameraFrame&, const ExposureSnapshot&, const SnapshotRays&, const OccupancyMap&) {
    ++done;
    if (progress) progress("frames fused", done, frames);
  };
  run.fusion =
      fuse_dataset_into_map(setup.inputs(), setup.setting(), checked_frame_images(setup.data), fused, FusionObservers{after_exposure, {}});
  run.fused_statistics = fused.statistics();
  run.fused = fused.map_at_resolution();
  run.laser_only = laser_only.map_at_resolution();
  return run;
}

}  // namespace fovx
