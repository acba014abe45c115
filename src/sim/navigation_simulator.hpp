#pragma once
// The navigation filter's output as the simulator emits it (docs/simulator.md): solutions at their own
// rate, each valid at t_nav and published a latency later (so a consumer must extrapolate, EQ-2.13).
// Their errors are a white component on every quantity and, optionally, the slowly varying error of a
// filtered GNSS/INS: per axis a second-order Gauss–Markov process whose derivative is the velocity's (or
// the Euler rate's) error, so position and velocity, attitude and rate err consistently.

#include <optional>
#include <vector>

#include "fovx/core/random.hpp"
#include "fovx/sim/trajectory.hpp"

namespace fovx::sim {

/// Per axis, a critically damped second-order Gauss–Markov process (Brown & Hwang, Introduction to
/// Random Signals and Applied Kalman Filtering, 4th ed., §2.9): autocorrelation
/// R(τ) = σ²·e^(−β|τ|)·(1 + β|τ|) with β = 1/time_constant_s; its derivative has standard deviation β·σ.
struct CorrelatedError {
  Vec3 sigma = Vec3::Zero();     ///< stationary standard deviation per axis (m, or rad for roll, pitch, yaw)
  double time_constant_s = 1.0;  ///< 1/β
};

/// The slowly varying errors of a filtered GNSS/INS solution.
struct CorrelatedNavigationError {
  CorrelatedError position_m;    ///< north, east, down
  CorrelatedError attitude_rad;  ///< roll, pitch, yaw
};

struct NavigationNoise {
  double rate_hz = 50.0;
  double latency_s = 0.03;
  // The white component, drawn anew for every solution.
  double sigma_position_m = 0.02;
  double sigma_velocity_m_s = 0.02;
  double sigma_acceleration_m_s2 = 0.05;
  double sigma_attitude_rad = 0.001;
  double sigma_attitude_rate_rad_s = 0.002;
  std::optional<CorrelatedNavigationError> correlated;  ///< none: white errors only (earlier versions)
};

struct PublishedSolution {
  NavigationSolution solution;  ///< in o; valid at solution.t_nav_s
  double t_publish_s = 0.0;
};

/// One axis of a CorrelatedError: the value and its derivative.
struct ErrorState {
  double value = 0.0;
  double rate = 0.0;
};

/// The exact discrete step of one axis of a second-order Gauss–Markov process over step_s (its
/// transition matrix and the process noise that keeps the stationary covariance diag(σ², β²σ²)).
class GaussMarkovStep {
public:
  GaussMarkovStep(double sigma, double time_constant_s, double step_s);
  ErrorState stationary_draw(Rng& rng) const;
  ErrorState next(const ErrorState& state, Rng& rng) const;

private:
  double phi_[2][2] = {{1, 0}, {0, 1}};
  double noise_lower_[2][2] = {{0, 0}, {0, 0}};  ///< Cholesky factor of the process noise
  double sigma_ = 0.0, rate_sigma_ = 0.0;
};

/// Solutions valid at k / rate for k = 0 … while ≤ duration.
std::vector<PublishedSolution> simulate_navigation(const Trajectory& trajectory, const NavigationNoise& noise, Rng& rng);

}  // namespace fovx::sim
