#pragma once
// spec: ALG-fused-integration (spec/4.5-competitive-fusion.md) — the fused map OT_F of a dataset as
// `fovx map --fusion` makes it: every scan and every snapshot in time order into one map
// (pipeline/dataset_fusion.hpp), and beside it the laser-only map of the same scans, with the same cell,
// approach and clamping, to show what the camera added.

#include <octomap/OcTree.h>
#include <memory>

#include "fovx/pipeline/fusion_run_inputs.hpp"
#include "fovx/pipeline/stage_progress.hpp"

namespace fovx {

struct FusedMapRun {
  std::unique_ptr<octomap::OcTree> fused, laser_only;  ///< at the setup's cell
  MapStatistics fused_statistics;                      ///< the fused map's scans, rays and cell updates
  FusedMapStatistics fusion;                           ///< what the fusion counted and timed
  double laser_only_s = 0.0;                           ///< the laser-only map's mapping time
};

/// OT_F and the laser-only map of the setup's dataset; progress counts the frames fused. Clamping as
/// FreeMarkingMapper's.
/// spec: ALG-fused-integration
FusedMapRun fused_map_run(const FusionRunInputs& setup, bool clamping, const StageProgress& progress = {});

}  // namespace fovx
