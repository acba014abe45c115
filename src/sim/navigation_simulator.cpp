#include "sim/navigation_simulator.hpp"

namespace fovx::sim {
namespace {

Vec3 noise3(Rng& rng, double sigma) {
  const double x = rng.standard_normal(), y = rng.standard_normal(), z = rng.standard_normal();
  return sigma * Vec3(x, y, z);
}

}  // namespace

std::vector<PublishedSolution> simulate_navigation(const Trajectory& trajectory, const NavigationNoise& noise,
                                                   Rng& rng) {
  std::vector<PublishedSolution> out;
  for (int k = 0;; ++k) {
    const double t = k / noise.rate_hz;
    if (t > trajectory.duration_s) break;
    NavigationSolution s = true_state_at(trajectory, t);
    s.t_o_b_m += noise3(rng, noise.sigma_position_m);
    s.v_o_b_m_s += noise3(rng, noise.sigma_velocity_m_s);
    s.a_o_b_m_s2 += noise3(rng, noise.sigma_acceleration_m_s2);
    const Vec3 angles = noise3(rng, noise.sigma_attitude_rad);
    s.euler.phi_rad += angles.x();
    s.euler.theta_rad += angles.y();
    s.euler.psi_rad += angles.z();
    const Vec3 rates = noise3(rng, noise.sigma_attitude_rate_rad_s);
    s.euler_rates.phi_rad_s += rates.x();
    s.euler_rates.theta_rad_s += rates.y();
    s.euler_rates.psi_rad_s += rates.z();
    out.push_back(PublishedSolution{s, t + noise.latency_s});
  }
  return out;
}

}  // namespace fovx::sim
