// The true trajectory's derivatives and the navigation solutions made from it.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>

#include "fovx/sim/navigation_simulator.hpp"
#include "support/geometry_generators.hpp"
#include "support/tolerances.hpp"

namespace {

using namespace fovx;
using namespace fovx::sim;
using fovx::test::uniform;

rc::Gen<Trajectory> any_flight() {
  return rc::gen::exec([] {
    Trajectory t;
    t.duration_s = 10.0;
    t.flight.start_o_m = *test::vec3_in(-10, 10);
    t.flight.velocity_o_m_s = *test::vec3_in(-5, 5);
    const int n = *rc::gen::inRange(0, 6);
    for (int i = 0; i < n; ++i) {
      t.flight.oscillations.push_back(
          Oscillation{static_cast<Oscillation::Axis>(*rc::gen::inRange(0, 6)), *uniform(-0.3, 0.3), *uniform(0.5, 8), *uniform(-3, 3)});
    }
    return t;
  });
}

}  // namespace

TEST_CASE("velocity, acceleration and Euler rates are the derivatives of the path", "[sim][property]") {
  rc::prop("central differences", [] {
    const Trajectory t = *any_flight();
    const double at = *uniform(0.1, 9.9), h = 1e-5;
    const NavigationSolution s = true_state_at(t, at), before = true_state_at(t, at - h), after = true_state_at(t, at + h);
    RC_ASSERT(((after.t_o_b_m - before.t_o_b_m) / (2 * h) - s.v_o_b_m_s).norm() < 1e-5);
    RC_ASSERT(((after.v_o_b_m_s - before.v_o_b_m_s) / (2 * h) - s.a_o_b_m_s2).norm() < 1e-4);
    RC_ASSERT(std::abs((after.euler.theta_rad - before.euler.theta_rad) / (2 * h) - s.euler_rates.theta_rad_s) < 1e-5);
    RC_ASSERT(std::abs((after.euler.phi_rad - before.euler.phi_rad) / (2 * h) - s.euler_rates.phi_rad_s) < 1e-5);
    RC_ASSERT(std::abs((after.euler.psi_rad - before.euler.psi_rad) / (2 * h) - s.euler_rates.psi_rad_s) < 1e-5);
  });
}

TEST_CASE("stations hold their pose, at rest", "[sim][analytic]") {
  Trajectory t;
  t.is_flight = false;
  t.station_dwell_s = 2.0;
  t.duration_s = 4.0;
  t.stations = {Station{0.0, PoseAtTime{Vec3(1, 2, 3), EulerAngles{0.1, 0.2, 0.3}}},
                Station{2.0, PoseAtTime{Vec3(4, 5, 6), EulerAngles{0.4, 0.5, 0.6}}}};
  CHECK(true_state_at(t, 1.9).t_o_b_m == Vec3(1, 2, 3));
  CHECK(true_state_at(t, 2.0).t_o_b_m == Vec3(4, 5, 6));
  CHECK(true_state_at(t, 3.0).euler.theta_rad == 0.5);
  CHECK(true_state_at(t, 3.0).v_o_b_m_s == Vec3::Zero());
  CHECK(true_state_at(t, 3.0).euler_rates.psi_rad_s == 0.0);
}

TEST_CASE("navigation solutions come at their rate, a latency after their validity, noisy around the truth", "[sim][analytic]") {
  Trajectory t;
  t.duration_s = 2.0;
  t.flight.velocity_o_m_s = Vec3(2, 0, 0);
  NavigationNoise noise;
  noise.rate_hz = 50.0;
  noise.latency_s = 0.03;
  Rng rng(5);
  const auto solutions = simulate_navigation(t, noise, rng);
  REQUIRE(solutions.size() == 101);  // 0, 0.02, …, 2.0
  double mean_error = 0.0, mean_square = 0.0;
  for (std::size_t k = 0; k < solutions.size(); ++k) {
    CHECK(solutions[k].solution.t_nav_s == fovx::test::near_exact(0.02 * static_cast<double>(k)));
    CHECK(solutions[k].t_publish_s - solutions[k].solution.t_nav_s == fovx::test::near_exact(0.03));
    const double error = solutions[k].solution.t_o_b_m.x() - 2.0 * solutions[k].solution.t_nav_s;
    mean_error += error / 101.0;
    mean_square += error * error / 101.0;
  }
  CHECK(std::abs(mean_error) < 4.0 * noise.sigma_position_m / std::sqrt(101.0));
  CHECK(std::sqrt(mean_square) == Approx(noise.sigma_position_m).epsilon(0.3));
  noise.sigma_position_m = noise.sigma_velocity_m_s = noise.sigma_acceleration_m_s2 = 0.0;
  noise.sigma_attitude_rad = noise.sigma_attitude_rate_rad_s = 0.0;
  const auto exact = simulate_navigation(t, noise, rng);
  CHECK(exact[50].solution.t_o_b_m.isApprox(Vec3(2.0, 0, 0)));
}
