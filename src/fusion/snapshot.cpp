#include "fovx/fusion/snapshot.hpp"

#include "fovx/fusion/segment_points.hpp"

namespace fovx {

SnapshotParameters snapshot_parameters_for(const InverseSensorModel& laser) {
  SnapshotParameters p;
  p.merge.sigma_l_m = laser.sigma_m;
  p.merge.threshold_m2 = laser.sigma_m * laser.sigma_m;
  return p;
}

Vec2 search_coordinates(const Vec2& q_px, SearchAxis axis) { return axis == SearchAxis::columns ? q_px : Vec2(q_px.y(), q_px.x()); }

std::optional<Segmentation> segmentation_of(const cv::Mat& edges, const ProjectedBuffer& projected, const Camera& edge_camera,
                                            const SnapshotParameters& parameters) {
  std::vector<Vec2> tail_px;
  for (const ProjectedBeam& beam : projected.tail) tail_px.push_back(beam.q_px);
  const auto axis = search_axis(tail_px);
  if (!axis) return std::nullopt;
  Segmentation s{*axis, {}, {}, {}, {}, {}};
  cv::Mat searched = edges;
  if (axis->axis == SearchAxis::rows) cv::transpose(edges, searched);
  std::vector<TailPoint> tail;
  for (const ProjectedBeam& beam : projected.tail) {
    tail.push_back(TailPoint{search_coordinates(beam.q_px, axis->axis), beam.range_m, beam.p_c.z()});
  }
  s.seeds = column_seeds(tail, SpotProjection{parameters.divergence_full_angle_rad, edge_camera.fx_px, searched.cols, searched.rows});
  std::vector<Pixel> seed_pixels;
  for (const Seed& seed : s.seeds) seed_pixels.push_back(seed.pixel);
  s.search = column_search(searched, seed_pixels);
  s.upper = split_into_lines(s.search.U, parameters.max_line_distance_px);
  s.lower = split_into_lines(s.search.D, parameters.max_line_distance_px);
  s.trapezoids = trapezoids_from(s.upper.subsets, s.lower.subsets);
  return s;
}

namespace {

void count_corner(CornerStatus status, SurfaceApproximation& a) {
  if (status == CornerStatus::behind) ++a.corners_behind;
  if (status == CornerStatus::grazing) ++a.corners_grazing;
  if (status == CornerStatus::far) ++a.corners_far;
}

}  // namespace

SurfaceApproximation surface_approximation(const Segmentation& segmentation, const ProjectedBuffer& projected, const Camera& camera,
                                           const SnapshotParameters& parameters) {
  const SearchAxis axis = segmentation.axis.axis;
  std::vector<Vec2> q_search;
  for (const ProjectedBeam& beam : projected.buffer) q_search.push_back(search_coordinates(beam.q_px, axis));
  const std::vector<Trapezoid>& trapezoids = segmentation.trapezoids.trapezoids;
  const std::vector<std::vector<int>> members = points_of_segments(trapezoids, q_search);

  SurfaceApproximation a;
  std::vector<std::vector<Vec3>> points_c(trapezoids.size());
  for (std::size_t s = 0; s < trapezoids.size(); ++s) {
    SnapshotSegment segment;
    for (std::size_t k = 0; k < 4; ++k) segment.corners_px[k] = search_coordinates(trapezoids[s].corners_px[k], axis);
    segment.points = members[s];
    for (const int i : members[s]) points_c[s].push_back(projected.buffer[static_cast<std::size_t>(i)].p_c);
    a.segments.push_back(segment);
  }
  a.merge = merged_planes(points_c, parameters.merge);
  for (const MergedPlane& merged : a.merge.planes) {
    const double variance = plane_variance_m2(merged.components);
    a.planes.push_back(SnapshotPlane{approximating_plane(merged.components), merged.components, variance,
                                     approximation_sigma_m(variance, parameters.merge.sigma_l_m), merged.segments});
  }
  for (std::size_t s = 0; s < a.segments.size(); ++s) {
    SnapshotSegment& segment = a.segments[s];
    segment.plane = a.merge.plane_of_segment[s];
    segment.condition = a.merge.condition_of_segment[s];
    if (segment.plane < 0) continue;
    segment.polygon.plane = a.planes[static_cast<std::size_t>(segment.plane)].plane;
    for (std::size_t k = 0; k < 4; ++k) {
      segment.polygon.corners[k] = backprojected_corner(camera, segment.polygon.plane, segment.corners_px[k], parameters.polygon);
      count_corner(segment.polygon.corners[k].status, a);
    }
  }
  return a;
}

Snapshot make_snapshot(const cv::Mat& edges, const std::vector<const ScanRays*>& buffer, const Transform<frame::c, frame::o>& T_c_from_o,
                       const Camera& camera, const SnapshotParameters& parameters) {
  Snapshot snapshot;
  if (buffer.empty()) return snapshot;
  const Camera edge_camera = camera_at_pyramid_level(camera, 1);
  snapshot.projected = projected_buffer(buffer, T_c_from_o, edge_camera);
  const auto segmentation = segmentation_of(edges, snapshot.projected, edge_camera, parameters);
  if (!segmentation) {
    snapshot.status = SnapshotStatus::tail_too_short;
    return snapshot;
  }
  snapshot.status = SnapshotStatus::made;
  snapshot.segmentation = *segmentation;
  snapshot.approximation = surface_approximation(*segmentation, snapshot.projected, camera, parameters);
  return snapshot;
}

SnapshotPolygons snapshot_polygons(const SurfaceApproximation& approximation) {
  SnapshotPolygons out;
  for (std::size_t k = 0; k < approximation.segments.size(); ++k) {
    if (approximation.segments[k].plane < 0) continue;
    out.polygons.push_back(approximation.segments[k].polygon);
    out.segments.push_back(static_cast<int>(k));
  }
  return out;
}

}  // namespace fovx
