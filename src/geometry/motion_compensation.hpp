#pragma once
// spec: EQ-2.20 (spec/2.3-sensors.md, used here because it is pure geometry)
// Each laser point is moved into o with the carrier pose at its own measurement time.

#include <vector>

#include "fovx/geometry/navigation_history.hpp"

namespace fovx {

/// One laser measurement in l with the time it was taken.
struct TimedLaserPoint {
  double t_s = 0.0;
  Vec3 p_l_m = Vec3::Zero();
};

/// The carrier's navigation history and the static mount of the laser on the carrier.
struct LaserPlatform {
  std::vector<NavigationSolution> navigation;  ///< strictly increasing t_nav_s
  Mat4 T_b_from_l = Mat4::Identity();
};

/// p_o,i = T_o_from_b(t_i)·T_b_from_l·p_l,i, with T_o_from_b(t_i) extrapolated by EQ-2.13 from the
/// latest solution valid at or before t_i (ERR-2.7 for the printed factor order).
/// spec: EQ-2.20
std::vector<Vec3> points_o_motion_compensated(const std::vector<TimedLaserPoint>& points, const LaserPlatform& platform);

/// The same with a history and a mounting that were checked once (for a whole recording): also the
/// buffered laser points of the cooperative fusion, each beam into o at its own time.
/// spec: EQ-2.20, EQ-4.1
std::vector<Vec3> points_o_motion_compensated(const std::vector<TimedLaserPoint>& points, const NavigationHistory& navigation,
                                              const Transform<frame::b, frame::l>& T_b_from_l);

/// T_o_from_l at time t_s: EQ-2.13 from the latest solution valid at or before t_s, then T_b_from_l. Its
/// translation is the laser's position in o, the origin of the beam measured at t_s.
/// spec: EQ-2.20
Mat4 transform_o_from_l_at(const LaserPlatform& platform, double t_s);

/// The uncompensated reference of Fig. 2.6: every point moved with the single pose at t_reference_s.
/// spec: EQ-2.20
std::vector<Vec3> points_o_single_pose(const std::vector<TimedLaserPoint>& points, const LaserPlatform& platform, double t_reference_s);

}  // namespace fovx
