#pragma once
// The true motion of the carrier b in o (docs/simulator.md): a smooth flight with attitude and position
// oscillations, or a list of stations held still (views of a calibration target). Positions, velocities,
// accelerations, Euler angles and their rates are exact derivatives of one analytic path.

#include <vector>

#include "fovx/geometry/pose_extrapolation.hpp"

namespace fovx::sim {

/// One sinusoid a·sin(2π t / T + φ) added to a position axis (m) or an Euler angle (rad).
struct Oscillation {
  enum class Axis { north, east, down, roll, pitch, yaw };
  Axis axis = Axis::pitch;
  double amplitude = 0.0;  ///< m for north/east/down, rad for roll/pitch/yaw
  double period_s = 1.0;
  double phase_rad = 0.0;
};

struct FlightPath {
  Vec3 start_o_m = Vec3::Zero();
  Vec3 velocity_o_m_s = Vec3::Zero();
  EulerAngles mean_attitude;
  std::vector<Oscillation> oscillations;
};

/// A pose held from t_begin_s until the next station begins.
struct Station {
  double t_begin_s = 0.0;
  PoseAtTime pose;
};

struct Trajectory {
  double duration_s = 0.0;
  bool is_flight = true;
  FlightPath flight;              ///< when is_flight
  std::vector<Station> stations;  ///< otherwise, increasing t_begin_s, the first at 0
  double station_dwell_s = 1.0;
};

/// The exact state at t_s, as a navigation solution valid at t_s.
NavigationSolution true_state_at(const Trajectory& trajectory, double t_s);

/// The exact pose of b in o at t_s.
PoseAtTime true_pose_at(const Trajectory& trajectory, double t_s);

}  // namespace fovx::sim
