// The error measures of §3.1.5 (ALG-calibration-errors).
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "fovx/calibration/calibration_errors.hpp"
#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/geometry/rotation.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"
#include "support/tolerances.hpp"

using namespace fovx;

namespace {

constexpr double kDeg = M_PI / 180.0;

Mat4 pose(double roll_deg, double pitch_deg, double yaw_deg, const Vec3& t) {
  return homogeneous_transform(rotation_b_from_s(EulerAngles{roll_deg * kDeg, pitch_deg * kDeg, yaw_deg * kDeg}), t);
}

}  // namespace

TEST_CASE("the error measures by hand", "[ALG-calibration-errors][ERR-3.7][analytic]") {
  // |Δt| = (0.03, 0.06, 0): mean 0.03 m. Euler angles (1, −2, 3)° against (0, 0, 0): mean 2°.
  const CalibrationErrors e = calibration_errors(pose(1, -2, 3, Vec3(0.03, 0.01, 0.5)), pose(0, 0, 0, Vec3(0, 0.07, 0.5)));
  CHECK(e.translation_m == fovx::test::near_exact(0.03));
  CHECK(e.rotation_deg == fovx::test::near_exact(2.0));
  CHECK(e.translation_norm_m == fovx::test::near_exact(std::sqrt(0.03 * 0.03 + 0.06 * 0.06)));
  // Yaw 179° against −179°: 2° across the wrap, not 358°; mean over three angles 2/3°; one rotation
  // about z by 2°.
  const CalibrationErrors wrap = calibration_errors(pose(0, 0, 179, Vec3::Zero()), pose(0, 0, -179, Vec3::Zero()));
  CHECK(wrap.rotation_deg == fovx::test::near_exact(2.0 / 3.0));
  CHECK(wrap.rotation_angle_deg == fovx::test::near_exact(2.0));
  Mat4 broken = Mat4::Identity();
  broken(0, 3) = std::nan("");
  CHECK(test::rejected_argument([&] { calibration_errors(broken, Mat4::Identity()); }) == "estimate");
}

TEST_CASE("the error measures are symmetric and vanish only at the truth", "[ALG-calibration-errors][property]") {
  rc::prop("two random mountings within 80 degrees", [] {
    const auto angle = [] { return *test::uniform(-80, 80); };
    const Mat4 a = pose(angle(), angle(), angle(), Vec3(*test::uniform(-1, 1), *test::uniform(-1, 1), *test::uniform(-1, 1)));
    const Mat4 b = pose(angle(), angle(), angle(), Vec3(*test::uniform(-1, 1), *test::uniform(-1, 1), *test::uniform(-1, 1)));
    const CalibrationErrors ab = calibration_errors(a, b), ba = calibration_errors(b, a);
    RC_ASSERT(std::abs(ab.translation_m - ba.translation_m) < 1e-12);
    RC_ASSERT(std::abs(ab.rotation_deg - ba.rotation_deg) < 1e-9);
    RC_ASSERT(std::abs(ab.rotation_angle_deg - ba.rotation_angle_deg) < 1e-9);
    RC_ASSERT(calibration_errors(a, a).rotation_angle_deg < 1e-6);
    RC_ASSERT(calibration_errors(a, a).translation_m == 0.0);
    RC_ASSERT(calibration_errors(a, a).rotation_deg < 1e-9);
    // ... and only there: two different mountings (almost surely, drawn at random) give errors > 0.
    RC_PRE((a - b).norm() > 1e-6);
    RC_ASSERT(ab.translation_norm_m > 0.0 || ab.rotation_angle_deg > 0.0);
    if ((a.topLeftCorner<3, 3>() - b.topLeftCorner<3, 3>()).norm() > 1e-6) RC_ASSERT(ab.rotation_angle_deg > 1e-6);
    if (ab.translation_norm_m > 0.0) RC_ASSERT(ab.translation_m > 0.0);
    // The mean of three absolute components lies between a third of the norm and the norm over √3.
    const double norm = (a.topRightCorner<3, 1>() - b.topRightCorner<3, 1>()).norm();
    RC_ASSERT(std::abs(ab.translation_norm_m - norm) < 1e-12);
    RC_ASSERT(ab.translation_m >= norm / 3.0 - 1e-12);
    RC_ASSERT(ab.translation_m <= norm / std::sqrt(3.0) + 1e-12);
  });
}
