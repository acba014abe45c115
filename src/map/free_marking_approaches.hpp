#pragma once
// spec: EQ-3.4, EQ-3.5 (spec/3.2-free-marking.md, "The approaches on the OcTree") — the remedies of §3.2
// compared in §3.2.5, each folding a sequence of scans into an octomap::OcTree.

#include <octomap/OcTree.h>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "fovx/map/free_marking.hpp"
#include "fovx/map/occupancy_map.hpp"
#include "fovx/map/scan_rays.hpp"

namespace fovx {

enum class FreeMarkingApproach { plain, A, B, andert, C };

/// An approach with its parameters; the presets name Table 3.1's sets (ERR-3.2, ERR-3.3).
struct ApproachParameters {
  FreeMarkingApproach approach = FreeMarkingApproach::plain;
  std::string name = "plain";
  int a_extra_levels = 0;              ///< A: λ = d_in − d_out ≥ 1
  int b_buffered_scans = 20;           ///< B: j ≥ 1
  FreeMarkingTolerances c_tolerances;  ///< C
};

/// "plain", "A2", "A3", "B1" … "B4", "andert", "C1" … "C4"; an InvalidArgument naming preset otherwise.
ApproachParameters approach_preset(const std::string& preset);

/// The names approach_preset knows, in order.
std::vector<std::string> approach_preset_names();

struct MapStatistics {
  long long scans = 0;
  long long rays = 0;
  long long cell_updates = 0;  ///< updates written into the tree ("inserts"), reinsertions included
};

/// Builds the map of one approach scan by scan.
class FreeMarkingMapper {
public:
  /// resolution_m is the map's cell size d_m (A inserts at d_m / 2^λ). Clamping as configure_clamping.
  FreeMarkingMapper(double resolution_m, ApproachParameters config, InverseSensorModel model, bool clamping = true);

  /// Throws an InvalidArgument naming resolution when the tree has grown past kMaxTreeNodes
  /// (map/mapping_work.hpp): a map too fine for the flight stops before it exhausts the memory.
  void add_scan(const ScanRays& scan);

  /// The map at d_m: the tree itself, or for A the fine tree read out λ levels up (max of the children).
  std::unique_ptr<octomap::OcTree> map_at_resolution() const;

  const octomap::OcTree& tree() const { return map_.tree(); }
  /// The map owner, for writers of other rays into the same tree (the fused map of §4.5).
  OccupancyMap& map() { return map_; }
  /// Scans and rays added here; cell updates of every writer of the map.
  MapStatistics statistics() const;

private:
  void integrate(const ScanRays& scan);

  double resolution_m_;
  ApproachParameters config_;
  InverseSensorModel model_;
  OccupancyMap map_;
  std::deque<std::vector<Vec3>> buffered_points_;  ///< B: the last j scans' points
  MapStatistics statistics_;
};

}  // namespace fovx
