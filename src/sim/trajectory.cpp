#include "fovx/sim/trajectory.hpp"

#include <cmath>
#include <numbers>

namespace fovx::sim {
namespace {

// Value, first and second derivative of one sinusoid at t.
struct Derivatives {
  double value, rate, acceleration;
};

Derivatives sinusoid(const Oscillation& o, double t_s) {
  const double w = 2.0 * std::numbers::pi / o.period_s;
  const double arg = w * t_s + o.phase_rad;
  return {o.amplitude * std::sin(arg), o.amplitude * w * std::cos(arg), -o.amplitude * w * w * std::sin(arg)};
}

NavigationSolution flight_state(const FlightPath& f, double t_s) {
  NavigationSolution s;
  s.t_nav_s = t_s;
  s.t_o_b_m = f.start_o_m + t_s * f.velocity_o_m_s;
  s.v_o_b_m_s = f.velocity_o_m_s;
  s.euler = f.mean_attitude;
  for (const Oscillation& o : f.oscillations) {
    const Derivatives d = sinusoid(o, t_s);
    switch (o.axis) {
      case Oscillation::Axis::north:
      case Oscillation::Axis::east:
      case Oscillation::Axis::down: {
        const int i = static_cast<int>(o.axis);
        s.t_o_b_m[i] += d.value;
        s.v_o_b_m_s[i] += d.rate;
        s.a_o_b_m_s2[i] += d.acceleration;
        break;
      }
      case Oscillation::Axis::roll:
        s.euler.phi_rad += d.value;
        s.euler_rates.phi_rad_s += d.rate;
        break;
      case Oscillation::Axis::pitch:
        s.euler.theta_rad += d.value;
        s.euler_rates.theta_rad_s += d.rate;
        break;
      case Oscillation::Axis::yaw:
        s.euler.psi_rad += d.value;
        s.euler_rates.psi_rad_s += d.rate;
        break;
    }
  }
  return s;
}

}  // namespace

NavigationSolution true_state_at(const Trajectory& trajectory, double t_s) {
  if (trajectory.is_flight) return flight_state(trajectory.flight, t_s);
  const Station* current = &trajectory.stations.front();
  for (const Station& station : trajectory.stations) {
    if (station.t_begin_s <= t_s) current = &station;
  }
  NavigationSolution s;
  s.t_nav_s = t_s;
  s.t_o_b_m = current->pose.t_o_b_m;
  s.euler = current->pose.euler;
  return s;
}

PoseAtTime true_pose_at(const Trajectory& trajectory, double t_s) {
  const NavigationSolution state = true_state_at(trajectory, t_s);
  return PoseAtTime{state.t_o_b_m, state.euler};
}

}  // namespace fovx::sim
