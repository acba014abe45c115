#include "fovx/pipeline/dataset_rays.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "fovx/core/data_error.hpp"
#include "fovx/core/file_error.hpp"
#include "fovx/core/index.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/geometry/motion_compensation.hpp"
#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/map/grid_index.hpp"
#include "fovx/sensors/scan_geometry.hpp"

namespace fovx {
namespace {

double beam_angle(const dataset::LaserDescription& laser, std::size_t i) {
  return laser.first_beam_angle_rad + static_cast<double>(i) * laser.angular_step_rad;
}

void count_skipped(double r, RayCounts& counts) {
  if (std::isnan(r))
    ++counts.invalid;
  else if (r > 0)
    ++counts.no_echo;
  else
    ++counts.too_close;
}

}  // namespace

std::optional<NavigationHistory> navigation_history(const dataset::Dataset& data) {
  if (data.navigation.empty()) return std::nullopt;
  std::vector<NavigationSolution> solutions;
  std::vector<double> t_publish_s;
  for (const auto& record : data.navigation) {
    solutions.push_back(record.solution);
    t_publish_s.push_back(record.t_publish_s);
  }
  return NavigationHistory(std::move(solutions), std::move(t_publish_s));
}

ScanRayMaker::ScanRayMaker(const dataset::Dataset& data)
    : laser_(data.manifest.laser),
      navigation_(navigation_history(data)),
      T_b_from_l_(Transform<frame::b, frame::l>::from_matrix(data.manifest.T_b_from_c * data.manifest.T_c_from_l, "T_b_from_l")) {}

ScanRays ScanRayMaker::rays_of(const dataset::LaserScan& scan, RayCounts& counts) const {
  const double first_solution_s = navigation_ ? navigation_->solutions().front().t_nav_s : INFINITY;
  return rays_with(scan, navigation_ ? &*navigation_ : nullptr, first_solution_s, counts);
}

std::pair<double, double> ScanRayMaker::beam_time_span_s(const dataset::LaserScan& scan) {
  const double beams = static_cast<double>(std::max<std::size_t>(scan.ranges_m.size(), 1) - 1);
  return {scan.t_start_s, scan.t_start_s + beams * scan.beam_dt_s};
}

ScanRays ScanRayMaker::rays_with(const dataset::LaserScan& scan, const NavigationHistory* navigation, double first_solution_s,
                                 RayCounts& counts) const {
  std::vector<TimedLaserPoint> points, origins;
  ScanRays rays{scan.index, {}, beam_time_span_s(scan).second};
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double r = scan.ranges_m[i];
    const double t = scan.t_start_s + static_cast<double>(i) * scan.beam_dt_s;
    if (!std::isfinite(r)) {
      count_skipped(r, counts);
    } else if (t < first_solution_s) {
      ++counts.before_navigation;
    } else {
      points.push_back({t, point_l_line_scanner(r, beam_angle(laser_, i))});
      origins.push_back({t, Vec3::Zero()});
      rays.rays.push_back(LaserRay{Vec3::Zero(), Vec3::Zero(), t, r, static_cast<int>(i)});
    }
  }
  counts.used += static_cast<long long>(points.size());
  if (!points.empty() && navigation == nullptr) {
    throw InvalidArgument("navigation", "must serve the beams measured after the first solution");
  }
  if (!points.empty()) {
    const std::vector<Vec3> ends_o = points_o_motion_compensated(points, *navigation, T_b_from_l_);
    const std::vector<Vec3> origins_o = points_o_motion_compensated(origins, *navigation, T_b_from_l_);
    for (std::size_t k = 0; k < rays.rays.size(); ++k) {
      rays.rays[k].origin_o = origins_o[k];
      rays.rays[k].end_o = ends_o[k];
    }
  }
  return rays;
}

std::vector<ScanRays> dataset_scan_rays(const dataset::Dataset& data, RayCounts& counts) {
  const ScanRayMaker maker(data);
  std::vector<ScanRays> scans;
  scans.reserve(data.scans.size());
  for (const dataset::LaserScan& scan : data.scans) scans.push_back(maker.rays_of(scan, counts));
  return scans;
}

std::optional<Vec3> true_hit_point_o(const dataset::LaserDescription& laser, const dataset::Truth& truth, const dataset::BeamTruth& beam) {
  if (!std::isfinite(beam.true_range_m)) return std::nullopt;
  if (beam.beam < 0 || beam.beam >= laser.beam_count) return std::nullopt;
  const Mat4 T_b_from_l = truth.T_b_from_c * truth.T_c_from_l;
  const Mat4 T_o_from_l = transform_o_from_b(beam.pose_b) * T_b_from_l;
  return transform_point(T_o_from_l, point_l_line_scanner(beam.true_range_m, beam_angle(laser, to_index(beam.beam))));
}

std::optional<Vec3> true_hit_point_o(const dataset::Dataset& data, const dataset::BeamTruth& beam) {
  if (!data.truth) return std::nullopt;
  return true_hit_point_o(data.manifest.laser, *data.truth, beam);
}

std::vector<Vec3> true_hit_points_o(const dataset::Dataset& data) {
  std::vector<Vec3> points;
  if (!data.truth) return points;
  for (const dataset::BeamTruth& b : data.truth->beams) {
    const auto scan = static_cast<std::size_t>(b.scan), beam = static_cast<std::size_t>(b.beam);
    if (scan >= data.scans.size() || beam >= data.scans[scan].ranges_m.size()) continue;
    if (!std::isfinite(data.scans[scan].ranges_m[beam])) continue;
    if (const auto p = true_hit_point_o(data, b)) points.push_back(*p);
  }
  return points;
}

namespace {

// The largest |coordinate| / resolution_m of the scan's ray ends, in cells.
double farthest_cell(const ScanRays& rays, double resolution_m) {
  double farthest = 0.0;
  for (const LaserRay& ray : rays.rays) {
    farthest = std::max({farthest, ray.origin_o.cwiseAbs().maxCoeff() / resolution_m, ray.end_o.cwiseAbs().maxCoeff() / resolution_m});
  }
  return farthest;
}

}  // namespace

void require_scan_inside_tree(const ScanRays& rays, const dataset::LaserScan& scan, const std::filesystem::path& directory,
                              double resolution_m) {
  require_positive(resolution_m, "resolution_m");
  const double farthest = farthest_cell(rays, resolution_m);
  if (farthest < kTreeHalfWidthCells) return;
  // Not a FileError: the dataset's reading takes those for a malformed row and reads on, and the map
  // cannot go on without the scan.
  throw DataError(file_error_message(directory / dataset::files::scans, scan.line, "",
                                     "scan " + std::to_string(scan.index) + " (t_start_s " + number_text(scan.t_start_s) + ") has rays " +
                                         number_text(farthest * resolution_m) + " m from o, outside the map's OcTree (±" +
                                         number_text(kTreeHalfWidthCells * resolution_m) +
                                         " m): is its time far from the navigation solutions'?"));
}

}  // namespace fovx
