// The navigation errors the simulator gives a filtered GNSS/INS (docs/simulator.md): the correlated
// component against its model, and the meadow's solutions as smooth as such a filter's output.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "fovx/sim/navigation_simulator.hpp"
#include "fovx/sim/scenario.hpp"

namespace {

using namespace fovx;
using namespace fovx::sim;

// R(τ)/σ² of a critically damped second-order Gauss–Markov process (Brown & Hwang).
double model_correlation(double lag_s, double time_constant_s) {
  const double x = lag_s / time_constant_s;
  return std::exp(-x) * (1.0 + x);
}

struct AxisErrors {
  std::vector<double> value, rate;
};

// North position and roll errors (solution minus truth) of every solution.
AxisErrors north_errors(const std::vector<PublishedSolution>& solutions, const Trajectory& t) {
  AxisErrors e;
  for (const PublishedSolution& p : solutions) {
    const NavigationSolution truth = true_state_at(t, p.solution.t_nav_s);
    e.value.push_back(p.solution.t_o_b_m.x() - truth.t_o_b_m.x());
    e.rate.push_back(p.solution.v_o_b_m_s.x() - truth.v_o_b_m_s.x());
  }
  return e;
}

double mean_product(const std::vector<double>& v, std::size_t lag) {
  double sum = 0.0;
  for (std::size_t k = 0; k + lag < v.size(); ++k) sum += v[k] * v[k + lag];
  return sum / static_cast<double>(v.size() - lag);
}

// The standard deviation of the difference between solutions lag apart.
double spread(const std::vector<double>& v, std::size_t lag) {
  double sum = 0.0;
  for (std::size_t k = 0; k + lag < v.size(); ++k) sum += (v[k + lag] - v[k]) * (v[k + lag] - v[k]);
  return std::sqrt(sum / static_cast<double>(v.size() - lag));
}

Trajectory still_flight(double duration_s) {
  Trajectory t;
  t.duration_s = duration_s;
  t.flight.velocity_o_m_s = Vec3(2, 0, 0);
  return t;
}

NavigationNoise correlated_only(double sigma_m, double time_constant_s) {
  NavigationNoise noise;
  noise.sigma_position_m = noise.sigma_velocity_m_s = noise.sigma_acceleration_m_s2 = 0.0;
  noise.sigma_attitude_rad = noise.sigma_attitude_rate_rad_s = 0.0;
  noise.correlated = CorrelatedNavigationError{CorrelatedError{Vec3::Constant(sigma_m), time_constant_s},
                                               CorrelatedError{Vec3::Constant(0.002), time_constant_s}};
  return noise;
}

}  // namespace

TEST_CASE("the correlated navigation error has the autocorrelation of a second-order Gauss-Markov process", "[sim][statistical]") {
  // 4000 s at 50 Hz with τ = 2 s: about 500 correlation times, so a variance is estimated to about 6 %.
  const double sigma = 0.1, tau = 2.0;
  const Trajectory t = still_flight(4000.0);
  Rng rng(20261224);
  const AxisErrors e = north_errors(simulate_navigation(t, correlated_only(sigma, tau), rng), t);
  REQUIRE(e.value.size() == 200001);
  CHECK(std::sqrt(mean_product(e.value, 0)) == Approx(sigma).epsilon(0.1));
  CHECK(std::sqrt(mean_product(e.rate, 0)) == Approx(sigma / tau).epsilon(0.1));
  for (const std::size_t lag : {25u, 50u, 100u, 200u}) {
    const double lag_s = 0.02 * static_cast<double>(lag);
    CHECK(mean_product(e.value, lag) / (sigma * sigma) == Approx(model_correlation(lag_s, tau)).margin(0.08));
  }
  SECTION("solutions 20, 100 and 200 ms apart differ as the model's structure function says") {
    for (const std::size_t lag : {1u, 5u, 10u}) {
      const double lag_s = 0.02 * static_cast<double>(lag);
      const double expected = sigma * std::sqrt(2.0 * (1.0 - model_correlation(lag_s, tau)));
      CHECK(spread(e.value, lag) == Approx(expected).epsilon(0.15));
    }
  }
  SECTION("the velocity error is the derivative of the position error") {
    double sum = 0.0;
    for (std::size_t k = 0; k + 1 < e.value.size(); ++k) {
      const double difference = (e.value[k + 1] - e.value[k]) / 0.02 - 0.5 * (e.rate[k] + e.rate[k + 1]);
      sum += difference * difference;
    }
    // The trapezoid misses the integral of the rate's own diffusion: (βh)^½/√3 of σ_v, 6 % here.
    CHECK(std::sqrt(sum / static_cast<double>(e.value.size() - 1)) < 0.12 * sigma / tau);
  }
}

TEST_CASE("the meadow's navigation is as smooth as a filtered GNSS/INS's: millimetres between close solutions", "[sim][finding]") {
  const Scenario s = load_scenario(FOVX_SOURCE_DIR "/fixtures/scenarios/meadow.json");
  Rng rng(s.seed);
  const AxisErrors e = north_errors(simulate_navigation(s.trajectory, s.navigation, rng), s.trajectory);
  const double per_20ms = spread(e.value, 1), per_200ms = spread(e.value, 10);
  // White errors of σ differ by √2·σ at every lag (meadow-v1: 28 mm, an implied 1.4 m/s); a filter's
  // smooth error differs by about a millimetre 20 ms apart and more the longer the lag.
  CHECK(per_20ms < 0.002);
  CHECK(per_200ms > 1.5 * per_20ms);
  CHECK(per_20ms / 0.02 < 0.1);
}
