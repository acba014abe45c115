#include "fovx/sim/pictures.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/dataset/dataset_writer.hpp"
#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/sensors/camera.hpp"
#include "fovx/sensors/scan_geometry.hpp"

namespace fovx::sim {
namespace {

namespace fs = std::filesystem;

constexpr int kMarginPx = 30;

// Maps north/east to top-view pixels over the bounding box of the given points.
struct TopViewFrame {
  double min_north, min_east, scale;
  int width, height;
  cv::Point pixel(const Vec3& p) const {
    return cv::Point(static_cast<int>(std::lround((p.y() - min_east) * scale)) + kMarginPx,
                     height - kMarginPx - static_cast<int>(std::lround((p.x() - min_north) * scale)));
  }
};

TopViewFrame frame_around(const std::vector<Vec3>& points) {
  Vec3 lo = points.front(), hi = points.front();
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double north = std::max(hi.x() - lo.x(), 1.0), east = std::max(hi.y() - lo.y(), 1.0);
  const double scale = 760.0 / std::max(north, east);
  return TopViewFrame{lo.x(), lo.y(), scale, static_cast<int>(east * scale) + 2 * kMarginPx,
                      static_cast<int>(north * scale) + 2 * kMarginPx};
}

void draw_box_footprint(cv::Mat& image, const TopViewFrame& f, const Box& b, const cv::Scalar& colour) {
  const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
  std::vector<cv::Point> corners;
  for (const auto& [u, v] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    const double x = u * b.half_size_m.x(), y = v * b.half_size_m.y();
    corners.push_back(f.pixel(b.center_o_m + Vec3(c * x - s * y, s * x + c * y, 0.0)));
  }
  cv::fillConvexPoly(image, corners, colour);
}

}  // namespace

std::vector<Vec3> scan_points_o(const Scenario& s, const SimulatedScan& scan) {
  std::vector<Vec3> points;
  const Mat4 T_b_from_l = s.truth.T_b_from_l();
  for (std::size_t i = 0; i < scan.readings.size(); ++i) {
    const double r = scan.readings[i].range_m;
    if (!std::isfinite(r)) continue;
    const Mat4 T_o_from_l = transform_o_from_b(scan.beam_poses_b[i]) * T_b_from_l;
    const Vec3 p_l = point_l_line_scanner(r, s.laser.first_beam_angle_rad + static_cast<double>(i) * s.laser.angular_step_rad);
    points.push_back(T_o_from_l.topLeftCorner<3, 3>() * p_l + T_o_from_l.topRightCorner<3, 1>());
  }
  return points;
}

cv::Mat image_with_points(const cv::Mat& grey, const Scenario& s, const Mat4& T_o_from_c, const std::vector<Vec3>& points_o) {
  cv::Mat colour;
  cv::cvtColor(grey, colour, cv::COLOR_GRAY2BGR);
  const auto T_c_from_o = Transform<frame::o, frame::c>::from_matrix(T_o_from_c, "T_o_from_c").inverse();
  for (const Vec3& p : points_o) {
    const ImageProjection seen = project_into_image(s.camera, T_c_from_o, p);
    if (seen.status == ProjectionStatus::behind_camera) continue;
    const Vec2& q = seen.q_px;
    cv::circle(colour, cv::Point(static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y()))), 1, cv::Scalar(0, 0, 255),
               cv::FILLED);
  }
  return colour;
}

cv::Mat top_view(const Scenario& s, const std::vector<Vec3>& trajectory_o, const std::vector<Vec3>& points_o) {
  std::vector<Vec3> extent = trajectory_o;
  extent.insert(extent.end(), points_o.begin(), points_o.end());
  const TopViewFrame f = frame_around(extent);
  cv::Mat image(f.height, f.width, CV_8UC3, cv::Scalar(235, 245, 235));
  const cv::Scalar object(60, 60, 60);
  for (const Vec3& p : points_o) cv::circle(image, f.pixel(p), 1, cv::Scalar(0, 0, 200), cv::FILLED);
  for (const Patch& p : s.scene.patches) {
    std::vector<cv::Point> corners;
    for (const auto& [u, v] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      corners.push_back(f.pixel(p.center_o_m + u * p.half_u_o_m + v * p.half_v_o_m));
    }
    cv::fillConvexPoly(image, corners, cv::Scalar(0, 170, 220));
    cv::polylines(image, corners, true, cv::Scalar(0, 140, 200), 2);
  }
  for (const Box& b : s.scene.boxes) draw_box_footprint(image, f, b, object);
  for (const BoxGroup& g : s.scene.box_groups) {
    for (const Box& b : g.boxes) draw_box_footprint(image, f, b, object);
  }
  for (const VerticalCylinder& c : s.scene.cylinders) {
    cv::circle(image, f.pixel(c.base_o_m), std::max(2, static_cast<int>(c.radius_m * f.scale)), object, cv::FILLED);
  }
  for (std::size_t i = 1; i < trajectory_o.size(); ++i) {
    cv::line(image, f.pixel(trajectory_o[i - 1]), f.pixel(trajectory_o[i]), cv::Scalar(200, 80, 0), 2);
  }
  const std::string legend =
      "north up, east right; 1 m = " + std::to_string(static_cast<int>(f.scale)) + " px; blue: trajectory, red: scan points, grey: objects";
  cv::putText(image, legend, cv::Point(8, f.height - 10), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1);
  return image;
}

std::vector<fs::path> write_pictures(const Scenario& s, const std::vector<SimulatedScan>& scans,
                                     const std::vector<double>& exposure_times_s, int frame, const fs::path& directory) {
  if (frame < 0 || frame >= static_cast<int>(exposure_times_s.size())) {
    throw InvalidArgument("picture_frame", "must lie in [0, " + std::to_string(exposure_times_s.size()) + ")");
  }
  const double t = exposure_times_s[static_cast<std::size_t>(frame)];
  std::size_t latest = 0;
  for (std::size_t k = 0; k < scans.size(); ++k) {
    if (scans[k].t_start_s <= t) latest = k;
  }
  const cv::Mat grey = cv::imread((directory / "camera" / dataset::frame_image_name(frame)).string(), cv::IMREAD_GRAYSCALE);
  const Mat4 T_o_from_c = transform_o_from_b(true_pose_at(s.trajectory, t)) * s.truth.T_b_from_c;
  fs::create_directories(directory / "pictures");
  std::vector<fs::path> written;
  char name[64];
  std::snprintf(name, sizeof name, "frame_%06d_with_scan.png", frame);
  written.push_back(directory / "pictures" / name);
  cv::imwrite(written.back().string(), image_with_points(grey, s, T_o_from_c, scan_points_o(s, scans[latest])));

  std::vector<Vec3> trajectory, points;
  for (double time = 0.0; time <= s.trajectory.duration_s; time += 0.05) trajectory.push_back(true_pose_at(s.trajectory, time).t_o_b_m);
  for (std::size_t k = 0; k < scans.size(); k += 4) {
    const auto p = scan_points_o(s, scans[k]);
    for (std::size_t i = 0; i < p.size(); i += 3) points.push_back(p[i]);
  }
  written.push_back(directory / "pictures" / "top_view.png");
  cv::imwrite(written.back().string(), top_view(s, trajectory, points));
  return written;
}

}  // namespace fovx::sim
