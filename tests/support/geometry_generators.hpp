#pragma once
// Shared test helpers: closeness of Eigen objects and rapidcheck generators for geometric inputs.

#include <rapidcheck.h>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <vector>

#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/geometry/rotation.hpp"

namespace fovx::test {

inline constexpr double kPi = std::numbers::pi;

template <typename A, typename B>
double max_abs_difference(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

/// A double uniformly in [lo, hi], from rapidcheck's integer generator so that shrinking works.
inline rc::Gen<double> uniform(double lo, double hi) {
  return rc::gen::map(rc::gen::inRange<int>(0, 1000001), [lo, hi](int k) { return lo + (hi - lo) * k / 1e6; });
}

/// Inside a rapidcheck property: each index 0 … count − 1, kept with a chance of percent in 100.
inline std::vector<int> random_indices(int count, int percent) {
  std::vector<int> kept;
  for (int x = 0; x < count; ++x) {
    if (*rc::gen::inRange(0, 100) < percent) kept.push_back(x);
  }
  return kept;
}

inline rc::Gen<Vec3> vec3_in(double lo, double hi) {
  return rc::gen::apply([](double x, double y, double z) { return Vec3(x, y, z); }, uniform(lo, hi), uniform(lo, hi), uniform(lo, hi));
}

/// Euler angles over the whole domain: Φ, Ψ in [−π, π], Θ in [−π/2, π/2].
inline rc::Gen<EulerAngles> any_euler() {
  return rc::gen::apply(
      [](double phi, double theta, double psi) {
        return EulerAngles{phi, theta, psi};
      },
      uniform(-kPi, kPi), uniform(-kPi / 2, kPi / 2), uniform(-kPi, kPi));
}

/// A rotation drawn from a random unit quaternion (independent of the Euler code under test).
inline rc::Gen<Mat3> any_rotation() {
  return rc::gen::map(rc::gen::apply([](double w, double x, double y, double z) { return Eigen::Vector4d(w, x, y, z); }, uniform(-1, 1),
                                     uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)),
                      [](Eigen::Vector4d q) {
                        if (q.norm() < 1e-3) q = Eigen::Vector4d(1, 0, 0, 0);
                        q.normalize();
                        return Eigen::Quaterniond(q(0), q(1), q(2), q(3)).toRotationMatrix();
                      });
}

inline rc::Gen<Mat4> any_rigid_transform() {
  return rc::gen::apply([](const Mat3& R, const Vec3& t) { return homogeneous_transform(R, t); }, any_rotation(), vec3_in(-100, 100));
}

}  // namespace fovx::test

#include "fovx/geometry/pose_extrapolation.hpp"

namespace fovx::test {

/// A carrier moving with constant acceleration and constant Euler-angle rates: the motion for which
/// eq. 2.13 is exact. at(t) is its true navigation solution at time t.
struct ConstantRateMotion {
  Vec3 p0 = Vec3::Zero(), v = Vec3::Zero(), a = Vec3::Zero();
  EulerAngles e0;
  EulerRates rates;

  NavigationSolution at(double t) const {
    NavigationSolution nav;
    nav.t_nav_s = t;
    nav.t_o_b_m = p0 + v * t + 0.5 * a * t * t;
    nav.v_o_b_m_s = v + a * t;
    nav.a_o_b_m_s2 = a;
    nav.euler = {e0.phi_rad + rates.phi_rad_s * t, e0.theta_rad + rates.theta_rad_s * t, e0.psi_rad + rates.psi_rad_s * t};
    nav.euler_rates = rates;
    return nav;
  }
};

/// A level carrier at north_m, moving north at speed_m_s, valid at t_nav_s.
inline NavigationSolution moving_north_at(double t_nav_s, double north_m, double speed_m_s) {
  NavigationSolution nav;
  nav.t_nav_s = t_nav_s;
  nav.t_o_b_m = Vec3(north_m, 0, 0);
  nav.v_o_b_m_s = Vec3(speed_m_s, 0, 0);
  return nav;
}

}  // namespace fovx::test
