#pragma once
// The navigation filter's output as the simulator emits it (docs/simulator.md): solutions at their own
// rate, each valid at t_nav and published a latency later (so a consumer must extrapolate, EQ-2.13),
// with Gaussian noise on every quantity.

#include <vector>

#include "core/random.hpp"
#include "sim/trajectory.hpp"

namespace fovx::sim {

struct NavigationNoise {
  double rate_hz = 50.0;
  double latency_s = 0.03;
  double sigma_position_m = 0.02;
  double sigma_velocity_m_s = 0.02;
  double sigma_acceleration_m_s2 = 0.05;
  double sigma_attitude_rad = 0.001;
  double sigma_attitude_rate_rad_s = 0.002;
};

struct PublishedSolution {
  NavigationSolution solution;  ///< in o; valid at solution.t_nav_s
  double t_publish_s = 0.0;
};

/// Solutions valid at k / rate for k = 0 … while ≤ duration.
std::vector<PublishedSolution> simulate_navigation(const Trajectory& trajectory, const NavigationNoise& noise,
                                                   Rng& rng);

}  // namespace fovx::sim
