#include "geometry/motion_compensation.hpp"

#include <algorithm>
#include <string>

#include "core/invalid_argument.hpp"
#include "core/require.hpp"
#include "geometry/rigid_transform.hpp"

namespace fovx {
namespace {

void require_valid_platform(const LaserPlatform& platform) {
  require_rigid_transform(platform.T_b_from_l, "T_b_from_l");
  if (platform.navigation.empty()) throw InvalidArgument("navigation", "must hold at least one solution");
  for (std::size_t i = 0; i < platform.navigation.size(); ++i) {
    const double t = platform.navigation[i].t_nav_s;
    require_finite(t, "navigation[" + std::to_string(i) + "].t_nav_s");
    if (i > 0 && t <= platform.navigation[i - 1].t_nav_s) {
      throw InvalidArgument("navigation[" + std::to_string(i) + "].t_nav_s",
                            "validity times must be strictly increasing");
    }
  }
}

const NavigationSolution& latest_solution_at(const std::vector<NavigationSolution>& navigation, double t_s,
                                             const std::string& argument) {
  require_finite(t_s, argument);
  const auto after = std::upper_bound(navigation.begin(), navigation.end(), t_s,
                                      [](double t, const NavigationSolution& nav) { return t < nav.t_nav_s; });
  if (after == navigation.begin()) {
    throw InvalidArgument(argument, "lies before the first navigation solution");
  }
  return *(after - 1);
}

Mat4 transform_o_from_l_checked(const LaserPlatform& platform, double t_s, const std::string& argument) {
  const NavigationSolution& nav = latest_solution_at(platform.navigation, t_s, argument);
  return compose(transform_o_from_b(pose_extrapolated(nav, t_s)), platform.T_b_from_l);
}

}  // namespace

std::vector<Vec3> points_o_motion_compensated(const std::vector<TimedLaserPoint>& points,
                                              const LaserPlatform& platform) {
  require_valid_platform(platform);
  std::vector<Vec3> points_o;
  points_o.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string argument = "points[" + std::to_string(i) + "]";
    require_finite(points[i].p_l_m, argument + ".p_l_m");
    points_o.push_back(transform_point(transform_o_from_l_checked(platform, points[i].t_s, argument + ".t_s"),
                                       points[i].p_l_m));
  }
  return points_o;
}

Mat4 transform_o_from_l_at(const LaserPlatform& platform, double t_s) {
  require_valid_platform(platform);
  return transform_o_from_l_checked(platform, t_s, "t_s");
}

std::vector<Vec3> points_o_single_pose(const std::vector<TimedLaserPoint>& points, const LaserPlatform& platform,
                                       double t_reference_s) {
  require_valid_platform(platform);
  const Mat4 T_o_from_l = transform_o_from_l_checked(platform, t_reference_s, "t_reference_s");
  std::vector<Vec3> points_o;
  points_o.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    require_finite(points[i].p_l_m, "points[" + std::to_string(i) + "].p_l_m");
    points_o.push_back(transform_point(T_o_from_l, points[i].p_l_m));
  }
  return points_o;
}

}  // namespace fovx
