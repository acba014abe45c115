#include "fovx/fusion/fused_integration.hpp"

#include <algorithm>
#include <optional>

#include "fovx/core/require.hpp"
#include "fovx/map/free_marking.hpp"
#include "fovx/map/grid_index.hpp"

namespace fovx {

std::vector<FusionEvent> fusion_events(const std::vector<double>& scan_end_times_s, const std::vector<double>& exposure_times_s) {
  std::vector<FusionEvent> events;
  events.reserve(scan_end_times_s.size() + exposure_times_s.size());
  for (std::size_t k = 0; k < scan_end_times_s.size(); ++k) {
    require_finite(scan_end_times_s[k], "scan_end_times_s");
    events.push_back(FusionEvent{FusionEventKind::scan, static_cast<int>(k), scan_end_times_s[k]});
  }
  for (std::size_t k = 0; k < exposure_times_s.size(); ++k) {
    require_finite(exposure_times_s[k], "exposure_times_s");
    events.push_back(FusionEvent{FusionEventKind::exposure, static_cast<int>(k), exposure_times_s[k]});
  }
  // Stable, and scans (kind 0) before exposures at one time: a scan complete at t_c is in the buffer.
  std::stable_sort(events.begin(), events.end(), [](const FusionEvent& a, const FusionEvent& b) {
    if (a.t_s != b.t_s) return a.t_s < b.t_s;
    return a.kind == FusionEventKind::scan && b.kind == FusionEventKind::exposure;
  });
  return events;
}

namespace {

// The laser trapezoid of every polygon's segment, in search coordinates; nullopt for a segment without points.
std::vector<std::optional<LaserTrapezoid>> laser_trapezoids(const Snapshot& snapshot, const SnapshotPolygons& polygons) {
  std::vector<std::optional<LaserTrapezoid>> out;
  for (const int segment : polygons.segments) {
    std::vector<Vec2> q_search;
    for (const int beam : snapshot.approximation.segments[static_cast<std::size_t>(segment)].points) {
      q_search.push_back(
          search_coordinates(snapshot.projected.buffer[static_cast<std::size_t>(beam)].q_px, snapshot.segmentation.axis.axis));
    }
    out.push_back(minimal_laser_trapezoid(q_search));
  }
  return out;
}

// Both ends inside the OcTree (lies_inside_tree): a point ray the map can hold.
bool ray_inside_tree(const PointRay& ray, double resolution_m) {
  return lies_inside_tree(ray.origin_o, resolution_m) && lies_inside_tree(ray.end_o, resolution_m);
}

}  // namespace

SnapshotRays approximated_point_rays(const Snapshot& snapshot, const SnapshotInputs& setting, const FusionModelParameters& parameters) {
  SnapshotRays out;
  if (snapshot.status != SnapshotStatus::made) return out;
  const SnapshotPolygons polygons = snapshot_polygons(snapshot.approximation);
  const PolygonParameters& polygon = setting.snapshot.polygon;
  out.sampling =
      approximated_points(polygons.polygons, setting.camera, setting.T_o_from_c, SamplingParameters{parameters.step_rad, polygon});
  const std::vector<std::optional<LaserTrapezoid>> trapezoids = laser_trapezoids(snapshot, polygons);
  const SnapshotView view{setting.camera, snapshot.segmentation.axis.axis, polygon};
  const double eta_l = setting.laser.eta;
  const Vec3 origin_o = setting.T_o_from_c.translation();
  for (const ApproximatedPoint& p : out.sampling.points) {
    const auto k = static_cast<std::size_t>(p.polygon);
    const SnapshotSegment& segment = snapshot.approximation.segments[static_cast<std::size_t>(polygons.segments[k])];
    const std::optional<LaserDistance> d =
        trapezoids[k] ? laser_distance_on_plane(*trapezoids[k], segment.polygon.plane, p.p_c, view) : std::nullopt;
    if (!d) {
      ++out.no_laser_distance;
      continue;
    }
    const double eta_d = parameters.reduce_by_distance ? eta_by_distance(eta_l, d->kl_m, d->kp_m) : eta_l;
    const double eta_z = parameters.reduce_by_range ? eta_by_range(eta_l, p.range_m, parameters.z_min_m) : eta_l;
    const double sigma_e = snapshot.approximation.planes[static_cast<std::size_t>(segment.plane)].sigma_e_m;
    const double eta = fused_significance(eta_l, eta_d, eta_z, parameters.combination);
    out.rays.push_back(PointRay{origin_o, p.p_o, approximated_point_model(setting.laser, sigma_e, eta, polygon.max_range_m), eta_d, eta_z});
  }
  out.sampling.points.clear();
  return out;
}

double map_sampling_step_rad(double resolution_m, double laser_reach_m) {
  require_positive(resolution_m, "resolution_m");
  require_positive(laser_reach_m, "laser_reach_m");
  return resolution_m / laser_reach_m;
}

long long integrate_point_rays(OccupancyMap& map, const std::vector<PointRay>& rays, const FreeMarkingRule& rule) {
  long long outside = 0;
  for (const PointRay& ray : rays) {
    if (!ray_inside_tree(ray, map.resolution_m())) {
      ++outside;
      continue;
    }
    map.integrate_ray(ray.origin_o, ray.end_o, ray.model, rule);
  }
  return outside;
}

long long integrate_snapshot_per_cell(OccupancyMap& map, const std::vector<PointRay>& rays, const FreeMarkingRule& rule) {
  long long outside = 0;
  AndertGrid grid;
  for (const PointRay& ray : rays) {
    if (!ray_inside_tree(ray, map.resolution_m())) {
      ++outside;
      continue;
    }
    grid.add(map.ray_updates(ray.origin_o, ray.end_o, ray.model, rule));
  }
  map.integrate_updates(grid.updates());
  return outside;
}

long long integrate_snapshot_rays(OccupancyMap& map, const std::vector<PointRay>& rays, const FusionModelParameters& parameters) {
  return parameters.weight == SnapshotWeight::per_cell ? integrate_snapshot_per_cell(map, rays, parameters.point_rule)
                                                       : integrate_point_rays(map, rays, parameters.point_rule);
}

}  // namespace fovx
