#include "fovx/geometry/motion_compensation.hpp"

#include <string>

#include "fovx/core/require.hpp"

namespace fovx {
namespace {

struct CheckedPlatform {
  NavigationHistory navigation;
  Transform<frame::b, frame::l> T_b_from_l;
};

CheckedPlatform checked(const LaserPlatform& platform) {
  auto T_b_from_l = Transform<frame::b, frame::l>::from_matrix(platform.T_b_from_l, "T_b_from_l");
  return CheckedPlatform{NavigationHistory(platform.navigation), T_b_from_l};
}

}  // namespace

std::vector<Vec3> points_o_motion_compensated(const std::vector<TimedLaserPoint>& points, const NavigationHistory& navigation,
                                              const Transform<frame::b, frame::l>& T_b_from_l) {
  std::vector<Vec3> points_o;
  points_o.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string argument = "points[" + std::to_string(i) + "]";
    require_finite(points[i].p_l_m, argument + ".p_l_m");
    const auto T_o_from_b = navigation.transform_o_from_b_at(points[i].t_s, NavigationChoice::valid_at, argument + ".t_s");
    points_o.push_back((T_o_from_b * T_b_from_l) * points[i].p_l_m);
  }
  return points_o;
}

std::vector<Vec3> points_o_motion_compensated(const std::vector<TimedLaserPoint>& points, const LaserPlatform& platform) {
  const CheckedPlatform p = checked(platform);
  return points_o_motion_compensated(points, p.navigation, p.T_b_from_l);
}

Mat4 transform_o_from_l_at(const LaserPlatform& platform, double t_s) {
  const CheckedPlatform p = checked(platform);
  return transform_o_from_sensor_at(p.navigation, p.T_b_from_l, t_s).matrix();
}

std::vector<Vec3> points_o_single_pose(const std::vector<TimedLaserPoint>& points, const LaserPlatform& platform, double t_reference_s) {
  const CheckedPlatform p = checked(platform);
  const auto T_o_from_l = p.navigation.transform_o_from_b_at(t_reference_s, NavigationChoice::valid_at, "t_reference_s") * p.T_b_from_l;
  std::vector<Vec3> points_o;
  points_o.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    require_finite(points[i].p_l_m, "points[" + std::to_string(i) + "].p_l_m");
    points_o.push_back(T_o_from_l * points[i].p_l_m);
  }
  return points_o;
}

}  // namespace fovx
