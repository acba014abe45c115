// spec: EQ-2.3, EQ-2.4, ALG-euler-from-rotation
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "fovx/core/invalid_argument.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;
using fovx::test::kPi;
using fovx::test::max_abs_difference;

TEST_CASE("elementary rotations turn basis vectors as the right-hand rule says", "[EQ-2.3][analytic]") {
  const Vec3 x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();
  CHECK(max_abs_difference(rotation_x(kPi / 2) * y, z) < 1e-15);
  CHECK(max_abs_difference(rotation_y(kPi / 2) * z, x) < 1e-15);
  CHECK(max_abs_difference(rotation_z(kPi / 2) * x, y) < 1e-15);
  // cos 60° = 1/2, sin 60° = √3/2, written out by hand.
  Mat3 expected;
  expected << 0.5, -std::sqrt(3.0) / 2, 0, std::sqrt(3.0) / 2, 0.5, 0, 0, 0, 1;
  CHECK(max_abs_difference(rotation_z(kPi / 3), expected) < 1e-15);
}

TEST_CASE("elementary rotations are proper, additive and inverted by the opposite angle", "[EQ-2.3][property]") {
  rc::prop("R(a) is orthonormal with det +1, R(a)R(b) = R(a+b), R(-a) = R(a)^T", [] {
    const double a = *fovx::test::uniform(-10, 10);
    const double b = *fovx::test::uniform(-10, 10);
    for (auto rotation : {&rotation_x, &rotation_y, &rotation_z}) {
      const Mat3 R = rotation(a);
      RC_ASSERT(max_abs_difference(R.transpose() * R, Mat3::Identity()) < 1e-14);
      RC_ASSERT(std::abs(R.determinant() - 1.0) < 1e-14);
      RC_ASSERT(max_abs_difference(rotation(a) * rotation(b), rotation(a + b)) < 1e-13);
      RC_ASSERT(max_abs_difference(rotation(-a), R.transpose()) < 1e-15);
    }
  });
}

TEST_CASE("yaw, pitch and roll move the body axes as a pilot expects in NED", "[EQ-2.4][analytic]") {
  // Yaw 90°: the nose (body x) points east (o y).
  CHECK(max_abs_difference(rotation_b_from_s({0, 0, kPi / 2}) * Vec3::UnitX(), Vec3::UnitY()) < 1e-15);
  // Pitch 90° nose up: the nose points up, i.e. along −z in NED.
  CHECK(max_abs_difference(rotation_b_from_s({0, kPi / 2, 0}) * Vec3::UnitX(), -Vec3::UnitZ()) < 1e-15);
  // Roll 90° right wing down: body y points down (+z).
  CHECK(max_abs_difference(rotation_b_from_s({kPi / 2, 0, 0}) * Vec3::UnitY(), Vec3::UnitZ()) < 1e-15);
  // Yaw 90° then roll 90°: the right wing still points down, the nose east.
  const Mat3 R = rotation_b_from_s({kPi / 2, 0, kPi / 2});
  CHECK(max_abs_difference(R * Vec3::UnitY(), Vec3::UnitZ()) < 1e-15);
  CHECK(max_abs_difference(R * Vec3::UnitX(), Vec3::UnitY()) < 1e-15);
}

TEST_CASE("the z-y'-x'' composition equals Eigen's intrinsic axis-angle product", "[EQ-2.4][property]") {
  rc::prop("R_b_from_s = AngleAxis(psi,z)·AngleAxis(theta,y)·AngleAxis(phi,x), proper rotation", [] {
    const EulerAngles e = *fovx::test::any_euler();
    const Mat3 oracle = (Eigen::AngleAxisd(e.psi_rad, Vec3::UnitZ()) * Eigen::AngleAxisd(e.theta_rad, Vec3::UnitY()) *
                         Eigen::AngleAxisd(e.phi_rad, Vec3::UnitX()))
                            .toRotationMatrix();
    const Mat3 R = rotation_b_from_s(e);
    RC_ASSERT(max_abs_difference(R, oracle) < 1e-14);
    RC_ASSERT(max_abs_difference(R.transpose() * R, Mat3::Identity()) < 1e-14);
    RC_ASSERT(std::abs(R.determinant() - 1.0) < 1e-14);
  });
}

TEST_CASE("non-finite Euler angles are rejected by name", "[EQ-2.4][analytic]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  try {
    rotation_b_from_s({0, nan, 0});
    FAIL("no exception");
  } catch (const InvalidArgument& e) {
    CHECK(e.argument() == "theta_rad");
  }
}

TEST_CASE("a non-finite angle of an elementary rotation is rejected under its symbol, not a generic name", "[EQ-2.3][analytic]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(test::rejected_argument([&] { rotation_x(nan); }) == "phi_rad");
  CHECK(test::rejected_argument([&] { rotation_y(nan); }) == "theta_rad");
  CHECK(test::rejected_argument([&] { rotation_z(-nan); }) == "psi_rad");
}

TEST_CASE("Euler angles of hand-written rotations, including gimbal lock", "[ALG-euler-from-rotation][analytic]") {
  Mat3 yaw90;
  yaw90 << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const EulerDecomposition a = euler_from_rotation(yaw90);
  CHECK_FALSE(a.gimbal_lock);
  CHECK(a.euler.psi_rad == Approx(kPi / 2).margin(1e-15));
  CHECK(a.euler.theta_rad == Approx(0).margin(1e-15));
  CHECK(a.euler.phi_rad == Approx(0).margin(1e-15));

  Mat3 pitch_up_90;  // nose up: body x → −z, body z → +x
  pitch_up_90 << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  const EulerDecomposition b = euler_from_rotation(pitch_up_90);
  CHECK(b.gimbal_lock);
  CHECK(b.euler.theta_rad == Approx(kPi / 2).margin(1e-15));
  CHECK(b.euler.phi_rad == 0.0);
  CHECK(b.euler.psi_rad == Approx(0).margin(1e-15));

  Mat3 yaw180;  // −0.0 entries make atan2 return −π; the domain is (−π, π].
  yaw180 << -1, -0.0, 0, -0.0, -1, 0, 0, 0, 1;
  CHECK(euler_from_rotation(yaw180).euler.psi_rad == kPi);
}

TEST_CASE("Euler decomposition inverts the composition everywhere", "[ALG-euler-from-rotation][property]") {
  rc::prop("rotation -> Euler -> rotation is the identity", [] {
    const Mat3 R = *fovx::test::any_rotation();
    const EulerDecomposition d = euler_from_rotation(R);
    RC_ASSERT(max_abs_difference(rotation_b_from_s(d.euler), R) < 1e-12);
    RC_ASSERT(std::abs(d.euler.theta_rad) <= kPi / 2);
    RC_ASSERT(d.euler.phi_rad > -kPi);
    RC_ASSERT(d.euler.psi_rad > -kPi);
  });
  rc::prop("Euler -> rotation -> Euler recovers the angles away from gimbal lock", [] {
    const EulerAngles e{*fovx::test::uniform(-3.1, 3.1), *fovx::test::uniform(-1.5, 1.5), *fovx::test::uniform(-3.1, 3.1)};
    const EulerDecomposition d = euler_from_rotation(rotation_b_from_s(e));
    RC_ASSERT(!d.gimbal_lock);
    RC_ASSERT(std::abs(d.euler.phi_rad - e.phi_rad) < 1e-12);
    RC_ASSERT(std::abs(d.euler.theta_rad - e.theta_rad) < 1e-12);
    RC_ASSERT(std::abs(d.euler.psi_rad - e.psi_rad) < 1e-12);
  });
  rc::prop("in gimbal lock the reported angles still reproduce the rotation", [] {
    const double sign = *rc::gen::element(-1.0, 1.0);
    const EulerAngles e{*fovx::test::uniform(-kPi, kPi), sign * kPi / 2, *fovx::test::uniform(-kPi, kPi)};
    const Mat3 R = rotation_b_from_s(e);
    const EulerDecomposition d = euler_from_rotation(R);
    RC_ASSERT(d.gimbal_lock);
    RC_ASSERT(d.euler.phi_rad == 0.0);
    RC_ASSERT(max_abs_difference(rotation_b_from_s(d.euler), R) < 1e-12);
  });
}

TEST_CASE("a matrix that is not a rotation is rejected by name", "[ALG-euler-from-rotation][analytic]") {
  Mat3 scaled = 1.01 * Mat3::Identity();
  Mat3 reflection = Mat3::Identity();
  reflection(2, 2) = -1;
  for (const Mat3& bad : {scaled, reflection}) {
    try {
      euler_from_rotation(bad);
      FAIL("no exception");
    } catch (const InvalidArgument& e) {
      CHECK(e.argument() == "R_b_from_s");
    }
  }
}
