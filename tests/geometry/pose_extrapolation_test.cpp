// spec: EQ-2.13, ALG-attitude-body-rates, ERR-2.6
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/geometry/pose_extrapolation.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;
using fovx::test::kPi;
using fovx::test::max_abs_difference;

namespace {

// The angle of the rotation that takes A to B.
double rotation_angle_between(const Mat3& A, const Mat3& B) { return Eigen::AngleAxisd(A.transpose() * B).angle(); }

}  // namespace

TEST_CASE("pose extrapolation by hand", "[EQ-2.13][analytic]") {
  NavigationSolution nav;
  nav.t_nav_s = 10.0;
  nav.t_o_b_m = Vec3(1, 2, 3);
  nav.v_o_b_m_s = Vec3(1, 0, 0);
  nav.a_o_b_m_s2 = Vec3(0, 2, 0);
  nav.euler = {0.1, -0.2, 3.0};
  nav.euler_rates = {0.2, 0.4, 0.5};
  const PoseAtTime pose = pose_extrapolated(nav, 10.5);
  // Δt = 0.5: x = 1 + 0.5, y = 2 + ½·2·0.25, z unchanged; angles + 0.5·rate (Ψ is not wrapped).
  CHECK(max_abs_difference(pose.t_o_b_m, Vec3(1.5, 2.25, 3)) < 1e-15);
  CHECK(pose.euler.phi_rad == Approx(0.2).epsilon(1e-15));
  CHECK(pose.euler.theta_rad == Approx(0.0).margin(1e-15));
  CHECK(pose.euler.psi_rad == Approx(3.25).epsilon(1e-15));
}

TEST_CASE("a measurement before the navigation solution is rejected", "[EQ-2.13][analytic]") {
  NavigationSolution nav;
  nav.t_nav_s = 1.0;
  try {
    pose_extrapolated(nav, 0.999);
    FAIL("no exception");
  } catch (const InvalidArgument& e) {
    CHECK(e.argument() == "t_s");
  }
  nav.v_o_b_m_s.y() = NAN;
  try {
    pose_extrapolated(nav, 2.0);
    FAIL("no exception");
  } catch (const InvalidArgument& e) {
    CHECK(e.argument() == "v_o_b_m_s");
  }
}

TEST_CASE("finite inputs whose extrapolation overflows are rejected as a t_s too far away", "[EQ-2.13][analytic]") {
  NavigationSolution nav;
  nav.a_o_b_m_s2.x() = 1.0;
  // ½·Δt²·a: (1e155)² overflows a double although Δt and a are finite.
  CHECK(test::rejected_argument([&] { pose_extrapolated(nav, 1e155); }) == "t_s");
  CHECK_NOTHROW(pose_extrapolated(nav, 1e150));
  nav.a_o_b_m_s2.x() = 0.0;
  nav.euler_rates.psi_rad_s = 1e300;  // Δt·Ψ̇ beyond the largest double
  CHECK(test::rejected_argument([&] { pose_extrapolated(nav, 1e10); }) == "t_s");
}

TEST_CASE("extrapolation is exact for constant acceleration and constant Euler rates", "[EQ-2.13][property]") {
  rc::prop("pose_extrapolated(truth(t_nav), t_s) = truth(t_s)", [] {
    const fovx::test::ConstantRateMotion motion{*fovx::test::vec3_in(-1000, 1000),
                                                *fovx::test::vec3_in(-30, 30),
                                                *fovx::test::vec3_in(-5, 5),
                                                *fovx::test::any_euler(),
                                                {*fovx::test::uniform(-1, 1), *fovx::test::uniform(-1, 1), *fovx::test::uniform(-1, 1)}};
    const double t_nav = *fovx::test::uniform(0, 100), dt = *fovx::test::uniform(0, 0.5);
    const PoseAtTime pose = pose_extrapolated(motion.at(t_nav), t_nav + dt);
    const NavigationSolution expected = motion.at(t_nav + dt);
    RC_ASSERT(max_abs_difference(pose.t_o_b_m, expected.t_o_b_m) < 1e-7);
    RC_ASSERT(std::abs(pose.euler.psi_rad - expected.euler.psi_rad) < 1e-11);
    RC_ASSERT(max_abs_difference(transform_o_from_b(pose).topLeftCorner<3, 3>(), rotation_b_from_s(expected.euler)) < 1e-11);
  });
}

TEST_CASE("body rates and Euler rates by hand", "[ALG-attitude-body-rates][analytic]") {
  // Level attitude: body rates are the Euler rates.
  const EulerRates level = euler_rates_from_body_rates({0, 0, 0.4}, Vec3(0.1, 0.2, 0.3));
  CHECK(level.phi_rad_s == Approx(0.1).epsilon(1e-15));
  CHECK(level.theta_rad_s == Approx(0.2).epsilon(1e-15));
  CHECK(level.psi_rad_s == Approx(0.3).epsilon(1e-15));
  // Rolled 90°: a body pitch rate q turns the heading instead of the pitch.
  const EulerRates rolled = euler_rates_from_body_rates({kPi / 2, 0, 0}, Vec3(0, 1, 0));
  CHECK(rolled.theta_rad_s == Approx(0).margin(1e-15));
  CHECK(rolled.psi_rad_s == Approx(1).epsilon(1e-15));
  // A constant yaw rate of 90°/s for 1 s from level: R_z(90°).
  const Mat3 R = attitude_extrapolated_body_rates(Mat3::Identity(), Vec3(0, 0, kPi / 2), 1.0);
  CHECK(max_abs_difference(R, rotation_z(kPi / 2)) < 1e-15);
  CHECK_THROWS_AS(euler_rates_from_body_rates({0, kPi / 2, 0}, Vec3(0, 0, 1)), InvalidArgument);
  CHECK_THROWS_AS(attitude_extrapolated_body_rates(Mat3::Identity(), Vec3(0, 0, 1), -0.1), InvalidArgument);
}

TEST_CASE("body-rate extrapolation is a flow and agrees with Euler-rate integration to first order",
          "[ALG-attitude-body-rates][property]") {
  rc::prop("exp flow: R(t1+t2) = R(t1) then t2; Euler-rate step matches to O(dt^2)", [] {
    const EulerAngles e{*fovx::test::uniform(-3, 3), *fovx::test::uniform(-1.2, 1.2), *fovx::test::uniform(-3, 3)};
    const Vec3 omega = *fovx::test::vec3_in(-2, 2);
    const double t1 = *fovx::test::uniform(0, 1), t2 = *fovx::test::uniform(0, 1);
    const Mat3 R0 = rotation_b_from_s(e);
    const Mat3 both = attitude_extrapolated_body_rates(R0, omega, t1 + t2);
    const Mat3 stepwise = attitude_extrapolated_body_rates(attitude_extrapolated_body_rates(R0, omega, t1), omega, t2);
    RC_ASSERT(max_abs_difference(both, stepwise) < 1e-12);
    RC_ASSERT(max_abs_difference(both.transpose() * both, Mat3::Identity()) < 1e-13);

    const double dt = 1e-4;
    const EulerRates rates = euler_rates_from_body_rates(e, omega);
    const EulerAngles stepped{e.phi_rad + dt * rates.phi_rad_s, e.theta_rad + dt * rates.theta_rad_s, e.psi_rad + dt * rates.psi_rad_s};
    const double c = std::cos(e.theta_rad);
    RC_ASSERT(rotation_angle_between(rotation_b_from_s(stepped), attitude_extrapolated_body_rates(R0, omega, dt)) <
              10.0 * dt * dt * (1.0 + omega.squaredNorm()) / (c * c));
  });
}

TEST_CASE("treating body rates as Euler rates in eq. 2.13 is wrong once the carrier is rolled", "[ERR-2.6][analytic]") {
  const EulerAngles rolled{0.5, 0.1, 0.0};
  const Vec3 omega_b(0.0, 0.3, 0.0);  // pure body pitch rate
  NavigationSolution naive;
  naive.euler = rolled;
  naive.euler_rates = {omega_b.x(), omega_b.y(), omega_b.z()};
  const Mat3 R_naive = rotation_b_from_s(pose_extrapolated(naive, 1.0).euler);
  const Mat3 R_exact = attitude_extrapolated_body_rates(rotation_b_from_s(rolled), omega_b, 1.0);
  CHECK(rotation_angle_between(R_naive, R_exact) > 0.05);
}
