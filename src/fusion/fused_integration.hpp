#pragma once
// spec: ALG-fused-integration, ALG-snapshot-cell-update (spec/4.5-competitive-fusion.md) — §4.2 and §4.5.2: the raw laser and the
// approximated points of every snapshot in one OcTree, OT_F. The scans keep flowing into the map as in
// the laser-only one (the bypass); each approximated point is one more ray, from the camera, with its
// own inverse sensor model (EQ-4.10, ALG-fused-significance).

#include <vector>

#include "fovx/fusion/approximated_points.hpp"
#include "fovx/fusion/laser_distance.hpp"
#include "fovx/fusion/significance.hpp"
#include "fovx/fusion/snapshot.hpp"
#include "fovx/map/occupancy_map.hpp"

namespace fovx {

/// How much one snapshot weighs in the map (ERR-4.20).
enum class SnapshotWeight {
  per_point,  ///< as printed: each approximated point one Bayes update of every cell its ray reaches
  per_cell,   ///< beyond the print: one update per cell and snapshot (ALG-snapshot-cell-update)
};

/// The parameters of the approximated points' models (FusionModelParameters of the spec).
struct FusionModelParameters {
  double step_rad = 0.0;  ///< Δ_s of ALG-approximated-points; 0: 1/f_x
  double z_min_m = 10.0;  ///< Z_min of EQ-4.14 (ERR-4.11)
  SignificanceCombination combination = SignificanceCombination::product;
  bool reduce_by_distance = true;  ///< η_d of EQ-4.11; off only to ablate it (the sculpting study): the
                                   ///< points without k and l are skipped all the same
  bool reduce_by_range = true;     ///< η(Z) of EQ-4.14; likewise
  /// The p̃ rays' rule: approach C(4) as for the laser (ERR-4.19); plain is the option that frees every
  /// cell a ray crosses.
  FreeMarkingRule point_rule = FreeMarkingRule::approach_c(approach_c_preset(4));
  SnapshotWeight weight = SnapshotWeight::per_point;
};

enum class FusionEventKind { scan, exposure };

struct FusionEvent {
  FusionEventKind kind = FusionEventKind::scan;
  int index = 0;     ///< into the scans or the exposures
  double t_s = 0.0;  ///< a scan's t_end, an exposure's t_c
};

/// Every scan at its t_end and every exposure at its t_c in time order, a scan first at equal times, and
/// in input order among equals of one kind. A non-finite time is an InvalidArgument naming it.
/// spec: ALG-fused-integration
std::vector<FusionEvent> fusion_events(const std::vector<double>& scan_end_times_s, const std::vector<double>& exposure_times_s);

/// One approximated point as a measurement: the ray from the camera origin to p̃ and its model.
struct PointRay {
  Vec3 origin_o = Vec3::Zero();
  Vec3 end_o = Vec3::Zero();
  InverseSensorModel model;
  double eta_d = 0.0;  ///< the reductions that made model.eta
  double eta_z = 0.0;
};

struct SnapshotRays {
  std::vector<PointRay> rays;
  ApproximatedPoints sampling;      ///< the grid's counts (its points are the rays' ends)
  long long no_laser_distance = 0;  ///< points skipped: no k and l on the plane (ALG-laser-distance), EQ-4.11 undefined
};

/// Where the snapshot was seen from and with which laser model: the full-resolution camera, its pose at
/// t_c, L (whose η_l and σ_l the points' models reduce and widen) and the snapshot's parameters.
struct SnapshotInputs {
  Camera camera;
  Transform<frame::o, frame::c> T_o_from_c;
  InverseSensorModel laser;
  SnapshotParameters snapshot;
};

/// The approximated points of a made snapshot (ALG-approximated-points) with their models: σ_E of their
/// polygon's plane (EQ-4.9), η_d from the segment's laser trapezoid (ALG-laser-trapezoid,
/// ALG-laser-distance, EQ-4.11), η(Z) of their range (EQ-4.14), one η (ALG-fused-significance) and the
/// model of EQ-4.10 with Z_max,F. A snapshot that was not made gives no ray.
/// spec: ALG-fused-integration
SnapshotRays approximated_point_rays(const Snapshot& snapshot, const SnapshotInputs& setting, const FusionModelParameters& parameters);

/// Δ_s for a map of cells d_m: the angle one cell subtends at the laser's reach, d_m/Z_max, so that
/// neighbouring rays are one cell apart out to where the planes have laser points and closer nearer by
/// (ERR-4.20; not Z_max,F, which is ∞ by Table 4.2, ERR-4.22). Both > 0 and finite.
/// spec: ALG-fused-integration
double map_sampling_step_rad(double resolution_m, double laser_reach_m);

/// Every point ray into the map through its owner, with the points' rule. Returns how many it left out:
/// those with an end outside the map's OcTree (lies_inside_tree). Such a point lies on a plane far
/// from o for a fine map (at 1 mm the tree reaches 32 m); the laser's rays are refused instead, since a
/// scan outside the tree has a wrong time (require_scan_inside_tree).
/// spec: ALG-fused-integration
long long integrate_point_rays(OccupancyMap& map, const std::vector<PointRay>& rays, const FreeMarkingRule& rule);

/// One snapshot's point rays as one update per cell (beyond the print): every ray's updates under rule on
/// the map as it was before the snapshot (OccupancyMap::ray_updates), folded by EQ-3.4 so that a cell
/// takes the largest p any of them gives it, then integrated once. The map no longer depends on how
/// many rays reach a cell: repeating a ray, or sampling more finely within a cell, changes nothing.
/// Returns how many rays it left out, as integrate_point_rays.
/// spec: ALG-snapshot-cell-update
long long integrate_snapshot_per_cell(OccupancyMap& map, const std::vector<PointRay>& rays, const FreeMarkingRule& rule);

/// The snapshot's point rays into the map as parameters.weight says, with parameters.point_rule.
/// spec: ALG-fused-integration, ALG-snapshot-cell-update
long long integrate_snapshot_rays(OccupancyMap& map, const std::vector<PointRay>& rays, const FusionModelParameters& parameters);

}  // namespace fovx
