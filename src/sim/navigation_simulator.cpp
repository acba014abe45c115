#include "fovx/sim/navigation_simulator.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace fovx::sim {
namespace {

Vec3 noise3(Rng& rng, double sigma) {
  const double x = rng.standard_normal(), y = rng.standard_normal(), z = rng.standard_normal();
  return sigma * Vec3(x, y, z);
}

// Three axes of one CorrelatedError, stepped together.
class CorrelatedAxes {
public:
  CorrelatedAxes(const CorrelatedError& error, double step_s, Rng& rng)
      : steps_{GaussMarkovStep(error.sigma.x(), error.time_constant_s, step_s),
               GaussMarkovStep(error.sigma.y(), error.time_constant_s, step_s),
               GaussMarkovStep(error.sigma.z(), error.time_constant_s, step_s)} {
    for (std::size_t i = 0; i < 3; ++i) states_[i] = steps_[i].stationary_draw(rng);
  }
  void advance(Rng& rng) {
    for (std::size_t i = 0; i < 3; ++i) states_[i] = steps_[i].next(states_[i], rng);
  }
  Vec3 values() const { return Vec3(states_[0].value, states_[1].value, states_[2].value); }
  Vec3 rates() const { return Vec3(states_[0].rate, states_[1].rate, states_[2].rate); }

private:
  std::array<GaussMarkovStep, 3> steps_;
  std::array<ErrorState, 3> states_{};
};

// Errors of roll, pitch, yaw and of their rates.
void add_attitude_errors(NavigationSolution& s, const Vec3& angles, const Vec3& rates) {
  s.euler.phi_rad += angles.x();
  s.euler.theta_rad += angles.y();
  s.euler.psi_rad += angles.z();
  s.euler_rates.phi_rad_s += rates.x();
  s.euler_rates.theta_rad_s += rates.y();
  s.euler_rates.psi_rad_s += rates.z();
}

void add_white_errors(NavigationSolution& s, const NavigationNoise& noise, Rng& rng) {
  s.t_o_b_m += noise3(rng, noise.sigma_position_m);
  s.v_o_b_m_s += noise3(rng, noise.sigma_velocity_m_s);
  s.a_o_b_m_s2 += noise3(rng, noise.sigma_acceleration_m_s2);
  const Vec3 angles = noise3(rng, noise.sigma_attitude_rad);
  const Vec3 rates = noise3(rng, noise.sigma_attitude_rate_rad_s);
  add_attitude_errors(s, angles, rates);
}

void add_correlated_errors(NavigationSolution& s, const CorrelatedAxes& position, const CorrelatedAxes& attitude) {
  s.t_o_b_m += position.values();
  s.v_o_b_m_s += position.rates();
  add_attitude_errors(s, attitude.values(), attitude.rates());
}

}  // namespace

// State (x, ẋ) with ẍ = −β²x − 2βẋ + w. exp(A·h) = e^(−βh)·[[1 + βh, h], [−β²h, 1 − βh]]; the process
// noise over h is Q = P∞ − Φ·P∞·Φᵀ with the stationary P∞ = diag(σ², β²σ²).
GaussMarkovStep::GaussMarkovStep(double sigma, double time_constant_s, double step_s)
    : sigma_(sigma), rate_sigma_(sigma / time_constant_s) {
  const double beta = 1.0 / time_constant_s, bh = beta * step_s, decay = std::exp(-bh);
  phi_[0][0] = decay * (1.0 + bh);
  phi_[0][1] = decay * step_s;
  phi_[1][0] = -decay * beta * bh;
  phi_[1][1] = decay * (1.0 - bh);
  const double p0 = sigma_ * sigma_, p1 = rate_sigma_ * rate_sigma_;
  const double q00 = p0 - (phi_[0][0] * phi_[0][0] * p0 + phi_[0][1] * phi_[0][1] * p1);
  const double q01 = -(phi_[0][0] * phi_[1][0] * p0 + phi_[0][1] * phi_[1][1] * p1);
  const double q11 = p1 - (phi_[1][0] * phi_[1][0] * p0 + phi_[1][1] * phi_[1][1] * p1);
  const double l00 = std::sqrt(std::max(q00, 0.0));
  const double l10 = l00 > 0.0 ? q01 / l00 : 0.0;
  noise_lower_[0][0] = l00;
  noise_lower_[1][0] = l10;
  noise_lower_[1][1] = std::sqrt(std::max(q11 - l10 * l10, 0.0));
}

ErrorState GaussMarkovStep::stationary_draw(Rng& rng) const {
  const double a = rng.standard_normal(), b = rng.standard_normal();
  return ErrorState{sigma_ * a, rate_sigma_ * b};
}

ErrorState GaussMarkovStep::next(const ErrorState& s, Rng& rng) const {
  const double a = rng.standard_normal(), b = rng.standard_normal();
  return ErrorState{phi_[0][0] * s.value + phi_[0][1] * s.rate + noise_lower_[0][0] * a,
                    phi_[1][0] * s.value + phi_[1][1] * s.rate + noise_lower_[1][0] * a + noise_lower_[1][1] * b};
}

std::vector<PublishedSolution> simulate_navigation(const Trajectory& trajectory, const NavigationNoise& noise, Rng& rng) {
  std::optional<CorrelatedAxes> position, attitude;
  const double step_s = 1.0 / noise.rate_hz;
  if (noise.correlated) {
    position.emplace(noise.correlated->position_m, step_s, rng);
    attitude.emplace(noise.correlated->attitude_rad, step_s, rng);
  }
  std::vector<PublishedSolution> out;
  for (int k = 0;; ++k) {
    const double t = k / noise.rate_hz;
    if (t > trajectory.duration_s) break;
    NavigationSolution s = true_state_at(trajectory, t);
    if (position) {
      if (k > 0) {
        position->advance(rng);
        attitude->advance(rng);
      }
      add_correlated_errors(s, *position, *attitude);
    }
    add_white_errors(s, noise, rng);
    out.push_back(PublishedSolution{s, t + noise.latency_s});
  }
  return out;
}

}  // namespace fovx::sim
