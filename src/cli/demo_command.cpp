#include "cli/demo_command.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <ostream>
#include <vector>

#include "geometry/local_frame.hpp"
#include "geometry/motion_compensation.hpp"
#include "geometry/rigid_transform.hpp"
#include "map/octree_integration.hpp"

namespace fovx::cli {
namespace {

// The default scenario: the carrier flies north towards a wall while turning, as in Fig. 2.6 but with
// rotation as well as translation. It becomes the simulator's default scenario in a later issue.
struct DemoScenario {
  Geodetic origin{52.3192, 10.5564, 80.0};  // DLR Braunschweig research airport
  double wall_north_m = 12.0;
  double speed_north_m_s = 10.0;
  double accel_north_m_s2 = 1.0;
  double altitude_m = 10.0;
  double yaw_rate_rad_s = 30.0 * std::numbers::pi / 180.0;
  double nav_rate_hz = 100.0;
  double scan_start_s = 0.1;
  int beams = 1081;
  double field_of_view_rad = 270.0 * std::numbers::pi / 180.0;
  double beam_increment_s = 1.0 / (40.0 * 1440.0);  // UTM-30LX: 1440 steps per 25 ms turn
  double max_range_m = 30.0;
};

NavigationSolution true_navigation_at(const DemoScenario& s, double t) {
  NavigationSolution nav;
  nav.t_nav_s = t;
  nav.t_o_b_m = Vec3(s.speed_north_m_s * t + 0.5 * s.accel_north_m_s2 * t * t, 0.0, -s.altitude_m);
  nav.v_o_b_m_s = Vec3(s.speed_north_m_s + s.accel_north_m_s2 * t, 0.0, 0.0);
  nav.a_o_b_m_s2 = Vec3(s.accel_north_m_s2, 0.0, 0.0);
  nav.euler.psi_rad = s.yaw_rate_rad_s * t;
  nav.euler_rates.psi_rad_s = s.yaw_rate_rad_s;
  return nav;
}

// The laser looks forward: its z axis along body x, its x axis along body y (right), y along body z.
Mat4 laser_mount_T_b_from_l() {
  Mat3 R_b_from_l;
  R_b_from_l << 0, 0, 1,
                1, 0, 0,
                0, 1, 0;
  return homogeneous_transform(R_b_from_l, Vec3(0.3, 0.0, 0.1));
}

struct DemoScan {
  LaserPlatform platform;
  std::vector<TimedLaserPoint> points;
};

// Each beam is cast at its own time from the true pose; beams that miss the wall are dropped.
DemoScan simulate_scan(const DemoScenario& s) {
  DemoScan scan;
  scan.platform.T_b_from_l = laser_mount_T_b_from_l();
  const double scan_end_s = s.scan_start_s + (s.beams - 1) * s.beam_increment_s;
  for (double t = 0.0; t <= scan_end_s + 1.0 / s.nav_rate_hz; t += 1.0 / s.nav_rate_hz) {
    scan.platform.navigation.push_back(true_navigation_at(s, t));
  }
  for (int i = 0; i < s.beams; ++i) {
    const double t = s.scan_start_s + i * s.beam_increment_s;
    const double phi = -0.5 * s.field_of_view_rad + i * s.field_of_view_rad / (s.beams - 1);
    const Vec3 direction_l(std::sin(phi), 0.0, std::cos(phi));
    const NavigationSolution truth = true_navigation_at(s, t);
    const Mat4 T_o_from_l =
        compose(transform_o_from_b(PoseAtTime{truth.t_o_b_m, truth.euler}), scan.platform.T_b_from_l);
    const Vec3 origin_o = T_o_from_l.topRightCorner<3, 1>();
    const Vec3 direction_o = T_o_from_l.topLeftCorner<3, 3>() * direction_l;
    if (direction_o.x() <= 1e-9) continue;
    const double range_m = (s.wall_north_m - origin_o.x()) / direction_o.x();
    if (range_m > s.max_range_m) continue;
    scan.points.push_back(TimedLaserPoint{t, range_m * direction_l});
  }
  return scan;
}

double max_wall_deviation_m(const std::vector<Vec3>& points_o, double wall_north_m) {
  double worst = 0.0;
  for (const Vec3& p : points_o) worst = std::max(worst, std::abs(p.x() - wall_north_m));
  return worst;
}

// Top view with the north axis stretched: distance from the wall against east, for both point clouds.
void draw_top_view(const DemoScenario& s, const std::vector<Vec3>& compensated, const std::vector<Vec3>& single,
                   const std::filesystem::path& file) {
  const int width = 900, height = 600, left = 70, top = 110, bottom = 60;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  double east_min = 0.0, east_max = 0.0, offset_min = -0.01, offset_max = 0.01;
  for (const auto* cloud : {&compensated, &single}) {
    for (const Vec3& p : *cloud) {
      east_min = std::min(east_min, p.y());
      east_max = std::max(east_max, p.y());
      offset_min = std::min(offset_min, p.x() - s.wall_north_m);
      offset_max = std::max(offset_max, p.x() - s.wall_north_m);
    }
  }
  const double margin = 0.15 * (offset_max - offset_min);
  offset_min -= margin;
  offset_max += margin;
  auto pixel = [&](double east_m, double offset_m) {
    return cv::Point(static_cast<int>(left + (east_m - east_min) / (east_max - east_min) * (width - left - 20)),
                     static_cast<int>(height - bottom - (offset_m - offset_min) / (offset_max - offset_min) *
                                                            (height - top - bottom)));
  };
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  const cv::Scalar black(0, 0, 0), gray(150, 150, 150), red(40, 40, 220);
  cv::line(image, pixel(east_min, 0.0), pixel(east_max, 0.0), gray, 3);
  for (int k = static_cast<int>(std::ceil(offset_min * 10)); k <= static_cast<int>(std::floor(offset_max * 10)); ++k) {
    const double tick = k / 10.0;
    char label[32];
    std::snprintf(label, sizeof label, "%+.1f m", tick);
    cv::putText(image, label, pixel(east_min, tick) + cv::Point(-65, 5), font, 0.4, gray, 1, cv::LINE_AA);
  }
  for (const Vec3& p : single) cv::circle(image, pixel(p.y(), p.x() - s.wall_north_m), 2, red, cv::FILLED);
  for (const Vec3& p : compensated) cv::circle(image, pixel(p.y(), p.x() - s.wall_north_m), 1, black, cv::FILLED);
  cv::putText(image, "One scan of a wall (gray line) while flying north at 10 m/s and turning at 30 deg/s",
              cv::Point(20, 30), font, 0.5, black, 1, cv::LINE_AA);
  cv::putText(image, "black: each beam with the pose at its own time (eq. 2.20)", cv::Point(20, 55), font, 0.5, black,
              1, cv::LINE_AA);
  cv::putText(image, "red: all beams with the pose at the end of the scan (Fig. 2.6, dotted)", cv::Point(20, 80), font,
              0.5, red, 1, cv::LINE_AA);
  cv::putText(image, "vertical: distance north of the wall (stretched); horizontal: east, from " +
                         std::to_string(static_cast<int>(east_min)) + " to " + std::to_string(static_cast<int>(east_max)) + " m",
              cv::Point(20, height - 20), font, 0.45, gray, 1, cv::LINE_AA);
  cv::imwrite(file.string(), image);
}

// Every compensated beam as a ray from the laser's position at its time into an OcTree (§2.5.2).
octomap::OcTree map_of_scan(const DemoScan& scan, const std::vector<Vec3>& points_o, double resolution_m) {
  octomap::OcTree tree(resolution_m);
  const InverseSensorModel model = inverse_model_presets::laser_hit_p08();
  for (std::size_t i = 0; i < points_o.size(); ++i) {
    const Vec3 origin_o = transform_o_from_l_at(scan.platform, scan.points[i].t_s).topRightCorner<3, 1>();
    integrate_updates(tree, ray_update(origin_o, points_o[i], resolution_m, model));
  }
  return tree;
}

}  // namespace

int run_demo(const std::filesystem::path& out_dir, std::ostream& out) {
  const DemoScenario scenario;
  out << "fovx demo: frames, motion compensation and OcTree mapping (spec/2.2-frames.md, EQ-2.20, spec/2.5-occupancy.md)\n";
  const DemoScan scan = simulate_scan(scenario);
  const double scan_end_s = scan.points.back().t_s;
  const std::vector<Vec3> compensated = points_o_motion_compensated(scan.points, scan.platform);
  const std::vector<Vec3> single = points_o_single_pose(scan.points, scan.platform, scan_end_s);
  out << "  simulated one UTM-30LX scan: " << scan.points.size() << " of " << scenario.beams
      << " beams hit a wall " << scenario.wall_north_m << " m north of the origin, scan lasted " << (scan_end_s - scan.points.front().t_s) * 1e3
      << " ms\n";
  out << "  max distance of the points from the wall, per-beam pose (eq. 2.20): "
      << max_wall_deviation_m(compensated, scenario.wall_north_m) << " m\n";
  out << "  max distance of the points from the wall, one pose for the scan:    "
      << max_wall_deviation_m(single, scenario.wall_north_m) << " m\n";
  const Vec3 wall_centre_ned(scenario.wall_north_m, 0.0, -scenario.altitude_m);
  const Geodetic wall = geodetic_from_ned(scenario.origin, wall_centre_ned);
  const Vec3 flat = ned_from_geodetic_flat_earth(scenario.origin, wall);
  out.precision(10);
  out << "  wall centre in WGS84: lat " << wall.lat_deg << " deg, lon " << wall.lon_deg << " deg, h " << wall.h_m
      << " m; flat-earth model puts it " << (flat - wall_centre_ned).norm() << " m from its exact NED position\n";
  std::filesystem::create_directories(out_dir);
  const std::filesystem::path picture = out_dir / "motion_compensation_top_view.png";
  draw_top_view(scenario, compensated, single, picture);
  out << "  wrote " << picture.string() << "\n";
  const octomap::OcTree tree = map_of_scan(scan, compensated, 0.1);
  std::size_t occupied = 0, free = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) (tree.isNodeOccupied(*it) ? occupied : free)++;
  const std::filesystem::path map_file = out_dir / "wall_scan.bt";
  std::ofstream map_stream(map_file, std::ios::binary);
  tree.writeBinaryConst(map_stream);  // liboctomap itself logs "Writing … done." on stderr
  out << "  mapped the " << compensated.size() << " beams into an OcTree at 0.1 m (p = 0.8 per hit, spec/2.5-occupancy.md): "
      << occupied << " occupied and " << free << " free leaves; wrote " << map_file.string() << " (octovis opens it)\n";
  return 0;
}

}  // namespace fovx::cli
