#pragma once
// The snapshot of §4.4 ("Momentaufnahme"): one exposure's edge image and the laser buffer projected into
// it, segmented into trapezoids (ALG-search-axis … ALG-trapezoids), each trapezoid's points
// (ALG-segment-points), planes (ALG-plane-conditions, EQ-4.7, ALG-plane-merging) and the polygons Ê_O
// (ALG-polygon-backprojection). Every step is a function of its own; this file composes them and
// carries the search axis: with rows, the steps run on the transposed edge image.

#include <opencv2/core.hpp>
#include <vector>

#include "fovx/fusion/laser_buffer.hpp"
#include "fovx/fusion/plane_merging.hpp"
#include "fovx/fusion/polygon_backprojection.hpp"
#include "fovx/fusion/pseudo_measurements.hpp"
#include "fovx/fusion/trapezoids.hpp"
#include "fovx/sensors/inverse_sensor_model.hpp"

namespace fovx {

struct SnapshotParameters {
  double divergence_full_angle_rad = 0.0044;  ///< γ of the scanner (EQ-2.15), for the pseudo-measurements
  double max_line_distance_px = 1.5;          ///< d_max of EQ-4.3
  MergeParameters merge;                      ///< plane conditions, σ_l and τ_merge
  PolygonParameters polygon;
};

/// The defaults with σ_l of the laser model and τ_merge = σ_l² (ALG-plane-merging, ERR-4.8).
SnapshotParameters snapshot_parameters_for(const InverseSensorModel& laser);

/// The segmentation of §4.4.1–4.4.2, in search coordinates (transposed image coordinates for rows).
struct Segmentation {
  SearchAxisChoice axis;
  std::vector<Seed> seeds;
  ColumnSearchResult search;
  LineSplit upper;
  LineSplit lower;
  TrapezoidSplit trapezoids;
};

/// A point of the image in search coordinates, and back: the identity for columns, (v, u) for rows.
Vec2 search_coordinates(const Vec2& q_px, SearchAxis axis);

/// The segmentation of the edge image (CV_8U, non-zero = edge) from the projected tail; nullopt when the
/// tail has fewer than two distinct points (tail_too_short). edge_camera is the edge image's camera.
std::optional<Segmentation> segmentation_of(const cv::Mat& edges, const ProjectedBuffer& projected, const Camera& edge_camera,
                                            const SnapshotParameters& parameters);

struct SnapshotSegment {
  std::array<Vec2, 4> corners_px;  ///< the trapezoid in edge-image coordinates
  std::vector<int> points;         ///< indices into ProjectedBuffer::buffer
  PlaneCondition condition = PlaneCondition::too_few_points;
  int plane = -1;          ///< index into Snapshot::planes; −1: removed
  SurfacePolygon polygon;  ///< the corners on the plane, when plane ≥ 0
};

struct SnapshotPlane {
  Plane plane;                        ///< in c at t_c
  PrincipalComponents<3> components;  ///< of all its segments' points
  double variance_m2 = 0.0;           ///< EQ-4.8
  double sigma_e_m = 0.0;             ///< EQ-4.9
  std::vector<int> segments;
};

struct SurfaceApproximation {
  std::vector<SnapshotSegment> segments;  ///< in trapezoid order
  std::vector<SnapshotPlane> planes;
  MergeResult merge;  ///< counts of the plane conditions and the merging
  int corners_behind = 0, corners_grazing = 0, corners_far = 0;
};

/// Points into segments, planes by ALG-plane-merging, the segments' corners on their planes; camera is
/// the full-resolution camera.
SurfaceApproximation surface_approximation(const Segmentation& segmentation, const ProjectedBuffer& projected, const Camera& camera,
                                           const SnapshotParameters& parameters);

enum class SnapshotStatus { made, no_scan, tail_too_short };

struct Snapshot {
  SnapshotStatus status = SnapshotStatus::no_scan;
  ProjectedBuffer projected;
  Segmentation segmentation;
  SurfaceApproximation approximation;
};

/// The polygons Ê_O of the segments that kept a plane, in segment order, with the segment of each.
struct SnapshotPolygons {
  std::vector<SurfacePolygon> polygons;
  std::vector<int> segments;  ///< index into SurfaceApproximation::segments, per polygon
};
SnapshotPolygons snapshot_polygons(const SurfaceApproximation& approximation);

/// The whole snapshot of one exposure from its edge image and the buffer (ALG-laser-buffer) seen from c
/// at t_c; camera is the full-resolution camera, the edge image its pyramid level 1 (gaussian).
Snapshot make_snapshot(const cv::Mat& edges, const std::vector<const ScanRays*>& buffer, const Transform<frame::c, frame::o>& T_c_from_o,
                       const Camera& camera, const SnapshotParameters& parameters);

}  // namespace fovx
