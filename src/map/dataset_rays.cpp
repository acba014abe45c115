#include "map/dataset_rays.hpp"

#include <cmath>

#include "geometry/motion_compensation.hpp"
#include "geometry/rigid_transform.hpp"
#include "sensors/scan_geometry.hpp"

namespace fovx {
namespace {

double beam_angle(const dataset::LaserDescription& laser, std::size_t i) {
  return laser.first_beam_angle_rad + static_cast<double>(i) * laser.angular_step_rad;
}

void count_skipped(double r, RayCounts& counts) {
  if (std::isnan(r)) ++counts.invalid;
  else if (r > 0) ++counts.no_echo;
  else ++counts.too_close;
}

}  // namespace

std::vector<ScanRays> dataset_scan_rays(const dataset::Dataset& data, RayCounts& counts) {
  LaserPlatform platform;
  platform.T_b_from_l = data.manifest.T_b_from_c * data.manifest.T_c_from_l;
  for (const auto& record : data.navigation) platform.navigation.push_back(record.solution);
  std::vector<ScanRays> scans;
  for (const dataset::LaserScan& scan : data.scans) {
    std::vector<TimedLaserPoint> points, origins;
    for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
      const double r = scan.ranges_m[i];
      const double t = scan.t_start_s + static_cast<double>(i) * scan.beam_dt_s;
      if (!std::isfinite(r)) {
        count_skipped(r, counts);
      } else if (platform.navigation.empty() || t < platform.navigation.front().t_nav_s) {
        ++counts.before_navigation;
      } else {
        points.push_back({t, point_l_line_scanner(r, beam_angle(data.manifest.laser, i))});
        origins.push_back({t, Vec3::Zero()});
      }
    }
    counts.used += static_cast<long long>(points.size());
    ScanRays rays;
    if (!points.empty()) {
      rays.ends_o = points_o_motion_compensated(points, platform);
      rays.origins_o = points_o_motion_compensated(origins, platform);
    }
    scans.push_back(std::move(rays));
  }
  return scans;
}

std::vector<Vec3> true_hit_points_o(const dataset::Dataset& data) {
  std::vector<Vec3> points;
  if (!data.truth) return points;
  const Mat4 T_b_from_l = data.truth->T_b_from_c * data.truth->T_c_from_l;
  for (const dataset::BeamTruth& b : data.truth->beams) {
    const auto scan = static_cast<std::size_t>(b.scan), beam = static_cast<std::size_t>(b.beam);
    if (scan >= data.scans.size() || beam >= data.scans[scan].ranges_m.size()) continue;
    if (!std::isfinite(data.scans[scan].ranges_m[beam]) || !std::isfinite(b.true_range_m)) continue;
    const Mat4 T_o_from_l = transform_o_from_b(b.pose_b) * T_b_from_l;
    points.push_back(transform_point(T_o_from_l, point_l_line_scanner(b.true_range_m, beam_angle(data.manifest.laser, beam))));
  }
  return points;
}

}  // namespace fovx
