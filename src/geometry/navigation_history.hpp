#pragma once
// spec: ALG-sensor-pose-at-time (spec/2.2-frames.md) — the pose of the carrier, and of any sensor
// mounted on it, at any time of a recording: EQ-2.13 from the navigation solution chosen for that time.

#include <optional>
#include <vector>

#include "fovx/geometry/frame_transform.hpp"
#include "fovx/geometry/pose_extrapolation.hpp"

namespace fovx {

/// Which navigation solution serves a measurement at t_s.
enum class NavigationChoice {
  valid_at,      ///< the latest solution valid at or before t_s (offline: later publications may be used)
  published_by,  ///< the latest solution published at or before t_s (online: the navigation latency counts)
};

/// A recording's navigation solutions, checked once: strictly increasing finite validity times, each
/// published no earlier than it is valid (the solutions' values are checked by EQ-2.13 where used).
class NavigationHistory {
public:
  /// t_publish_s may be empty (published when valid: no latency) or hold one time per solution.
  /// Errors name navigation[i].t_nav_s, navigation[i].t_publish_s or navigation (empty, sizes).
  explicit NavigationHistory(std::vector<NavigationSolution> solutions, std::vector<double> t_publish_s = {});

  const std::vector<NavigationSolution>& solutions() const { return solutions_; }

  /// The solution that serves t_s (valid_at: the latest with t_nav_s ≤ t_s; published_by: the latest of
  /// those also published by t_s), or nullptr when there is none; an InvalidArgument naming t_s when it is
  /// not finite.
  /// spec: ALG-sensor-pose-at-time
  const NavigationSolution* solution_for(double t_s, NavigationChoice choice = NavigationChoice::valid_at) const;

  /// T_o_from_b(t_s) by EQ-2.13 from solution_for(t_s); an InvalidArgument naming argument when there
  /// is no solution for t_s or t_s is not finite.
  /// spec: ALG-sensor-pose-at-time
  Transform<frame::o, frame::b> transform_o_from_b_at(double t_s, NavigationChoice choice = NavigationChoice::valid_at,
                                                      std::string_view argument = "t_s") const;

private:
  std::vector<NavigationSolution> solutions_;
  std::vector<double> t_publish_s_;
};

/// T_o_from_s(t_s) = T_o_from_b(t_s)·T_b_from_s for a sensor s mounted rigidly on the carrier.
/// spec: ALG-sensor-pose-at-time
template <typename Sensor>
Transform<frame::o, Sensor> transform_o_from_sensor_at(const NavigationHistory& navigation, const Transform<frame::b, Sensor>& T_b_from_s,
                                                       double t_s, NavigationChoice choice = NavigationChoice::valid_at) {
  return navigation.transform_o_from_b_at(t_s, choice) * T_b_from_s;
}

/// T_o_from_b of a pose, checked once (EQ-2.4 for the rotation, EQ-2.5 for the layout).
/// spec: EQ-2.13
Transform<frame::o, frame::b> transform_o_from_b_checked(const PoseAtTime& pose);

}  // namespace fovx
