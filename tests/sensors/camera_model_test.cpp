// spec: EQ-2.28 … EQ-2.31, ALG-pixel-ray, ERR-2.14
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "fovx/sensors/camera_model.hpp"
#include "fovx/sensors/presets.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"
#include "support/tolerances.hpp"

using namespace fovx;
using fovx::test::kPi;
using fovx::test::max_abs_difference;
using fovx::test::rejected_argument;
using fovx::test::uniform;

namespace {

Mat3 dmk_camera_matrix() { return camera_matrix(imagingsource_dmk_21f04().intrinsics()); }

}  // namespace

TEST_CASE("camera matrix by hand, with and without shear", "[EQ-2.29][analytic]") {
  CameraIntrinsics in;
  in.camera_constant_m = 4e-3;
  in.pixel_pitch_x_m = 5e-6;
  in.pixel_pitch_y_m = 4e-6;
  in.x0_px = 320;
  in.y0_px = 240;
  Mat3 expected;
  expected << 800, 0, 320, 0, 1000, 240, 0, 0, 1;
  CHECK(max_abs_difference(camera_matrix(in), expected) < 1e-9);
  in.axis_angle_rad = kPi / 4;  // cot 45° = 1, sin 45° = 1/√2
  expected << 800, -800, 320, 0, 1000 * std::sqrt(2.0), 240, 0, 0, 1;
  CHECK(max_abs_difference(camera_matrix(in), expected) < 1e-9);
  in.axis_angle_rad = 0.0;
  CHECK(rejected_argument([&] { camera_matrix(in); }) == "axis_angle_rad");
}

TEST_CASE("the camera matrix scales with the camera constant and is upper triangular", "[EQ-2.29][property]") {
  rc::prop("K(a·c) = diag(a, a, 1)·(K(c) − H) + H; K is upper triangular with K22 = 1", [] {
    CameraIntrinsics in;
    in.camera_constant_m = *uniform(1e-3, 50e-3);
    in.pixel_pitch_x_m = *uniform(2e-6, 10e-6);
    in.pixel_pitch_y_m = *uniform(2e-6, 10e-6);
    in.axis_angle_rad = *uniform(1.2, 1.9);
    const double a = *uniform(0.5, 2);
    const Mat3 K = camera_matrix(in);
    in.camera_constant_m *= a;
    const Mat3 K_scaled = camera_matrix(in);
    RC_ASSERT(std::abs(K_scaled(0, 0) - a * K(0, 0)) < 1e-9 * K(0, 0));
    RC_ASSERT(std::abs(K_scaled(0, 1) - a * K(0, 1)) < 1e-9 * K(0, 0));
    RC_ASSERT(std::abs(K_scaled(1, 1) - a * K(1, 1)) < 1e-9 * K(1, 1));
    RC_ASSERT(K(1, 0) == 0.0);
    RC_ASSERT(K(2, 0) == 0.0);
    RC_ASSERT(K(2, 1) == 0.0);
    RC_ASSERT(K(2, 2) == 1.0);
  });
}

TEST_CASE("projection of points in front of and behind a hand-placed camera", "[EQ-2.28][EQ-2.30][EQ-2.31][analytic]") {
  const Mat3 K = dmk_camera_matrix();
  // On the optical axis 10 m ahead: the principal point; 1 m right at 10 m: 58 px right of it.
  CHECK(max_abs_difference(*project_camera_point(K, Vec3(0, 0, 10)), Vec2(319.5, 239.5)) < 1e-12);
  CHECK(max_abs_difference(*project_camera_point(K, Vec3(1, 0, 10)), Vec2(377.5, 239.5)) < 1e-12);
  CHECK_FALSE(project_camera_point(K, Vec3(0, 0, -1)).has_value());
  // A camera at (5, 0, −2) in o looking north (c_z = o_x, c_x = o_y, c_y = o_z): a point 10 m north of it.
  Mat3 R_o_from_c;
  R_o_from_c << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  const Mat4 T_o_from_c = homogeneous_transform(R_o_from_c, Vec3(5, 0, -2));
  const Mat34 P = projection_matrix(K, T_o_from_c);
  CHECK(max_abs_difference(*project_world_point(P, Vec3(15, 1, -2)), Vec2(377.5, 239.5)) < 1e-12);
  CHECK_FALSE(project_world_point(P, Vec3(0, 0, -2)).has_value());
  CHECK(rejected_argument([&] { projection_matrix(K, 2 * T_o_from_c); }) == "T_o_from_c");
}

TEST_CASE("projecting through P equals moving into c and applying K", "[EQ-2.28][EQ-2.30][EQ-2.31][property]") {
  rc::prop("P·p_o = K·(T_c_from_o·p_o) for points in front of the camera", [] {
    const Mat3 K = dmk_camera_matrix();
    const Mat4 T_o_from_c = *fovx::test::any_rigid_transform();
    const Vec3 p_c = Vec3(*uniform(-5, 5), *uniform(-5, 5), *uniform(0.5, 50));
    const Vec3 p_o = transform_point(T_o_from_c, p_c);
    const auto via_P = project_world_point(projection_matrix(K, T_o_from_c), p_o);
    const auto via_c = project_camera_point(K, p_c);
    RC_ASSERT(via_P.has_value());
    RC_ASSERT(max_abs_difference(*via_P, *via_c) < 1e-7);
  });
}

TEST_CASE("a projection matrix counts only up to scale, of either sign", "[EQ-2.28][ERR-2.23][property]") {
  // Before ERR-2.23, −P saw exactly the points behind the camera.
  rc::prop("λ·P sees the same points at the same pixels as P, for λ of either sign", [] {
    const Mat34 P = projection_matrix(dmk_camera_matrix(), *fovx::test::any_rigid_transform());
    const double lambda = *uniform(0.01, 100) * (*rc::gen::arbitrary<bool>() ? 1.0 : -1.0);
    const Vec3 p_o = Vec3(*uniform(-50, 50), *uniform(-50, 50), *uniform(-50, 50));
    const auto direct = project_world_point(P, p_o), scaled = project_world_point(lambda * P, p_o);
    RC_ASSERT(direct.has_value() == scaled.has_value());
    if (direct) RC_ASSERT(max_abs_difference(*direct, *scaled) < 1e-9 * (1.0 + direct->norm()));
  });
}

TEST_CASE("a projection matrix whose left block is singular is no camera", "[EQ-2.28][ERR-2.23][analytic]") {
  Mat34 P = Mat34::Zero();
  P(0, 0) = P(1, 1) = 1.0;  // third row zero: M has rank 2
  P(2, 3) = 1.0;
  CHECK(rejected_argument([&] { project_world_point(P, Vec3(1, 2, 3)); }) == "P");
}

TEST_CASE("pixel rays by hand", "[ALG-pixel-ray][analytic]") {
  const Mat3 K = dmk_camera_matrix();
  CHECK(max_abs_difference(ray_c_from_pixel(K, Vec2(319.5, 239.5)), Vec3(0, 0, 1)) < 1e-15);
  CHECK(max_abs_difference(ray_c_from_pixel(K, Vec2(319.5 + 580, 239.5)), Vec3(1, 0, 1).normalized()) < 1e-15);
  CHECK(rejected_argument([&] { ray_c_from_pixel(K, Vec2(NAN, 0)); }) == "q_px");
}

TEST_CASE("a pixel's ray projects back onto the pixel", "[ALG-pixel-ray][property]") {
  rc::prop("project(s·ray(q)) = q for every depth s > 0", [] {
    CameraIntrinsics in = imagingsource_dmk_21f04().intrinsics();
    in.axis_angle_rad = *uniform(1.3, 1.8);
    const Mat3 K = camera_matrix(in);
    const Vec2 q(*uniform(0, 639), *uniform(0, 479));
    const Vec3 ray = ray_c_from_pixel(K, q);
    RC_ASSERT(std::abs(ray.norm() - 1) < 1e-15);
    RC_ASSERT(ray.z() > 0);
    RC_ASSERT(max_abs_difference(*project_camera_point(K, *uniform(0.1, 100) * ray), q) < 1e-9);
  });
}

TEST_CASE("the DMK 21F04 preset: 580 px over 640 × 480 px is 57.8° × 45.0°, not the printed 70° × 48°", "[ERR-2.14][analytic]") {
  const CameraPreset camera = imagingsource_dmk_21f04();
  CHECK(camera.horizontal_field_of_view_rad() * 180 / kPi == fovx::test::near_exact(2 * std::atan(320.0 / 580.0) * 180 / kPi));
  CHECK(camera.horizontal_field_of_view_rad() * 180 / kPi == Approx(57.77).margin(0.01));
  CHECK(camera.vertical_field_of_view_rad() * 180 / kPi == Approx(44.96).margin(0.01));
  CHECK(dmk_camera_matrix()(0, 0) == Approx(580.0).epsilon(1e-12));
}

TEST_CASE("the UTM-30LX preset: 1081 beams 0.25° apart over 270°, 40 scans per second", "[ALG-line-scanner-point][analytic]") {
  const LineScannerPreset laser = hokuyo_utm_30lx();
  CHECK(laser.angular_step_rad() * 180 / kPi == Approx(0.25).epsilon(1e-12));
  CHECK(laser.beam_angle_rad(0) * 180 / kPi == Approx(-135.0).epsilon(1e-12));
  CHECK(laser.beam_angle_rad(540) == Approx(0.0).margin(1e-12));
  CHECK(laser.beam_angle_rad(1080) * 180 / kPi == Approx(135.0).epsilon(1e-12));
  CHECK(laser.beam_time_increment_s() == Approx(1.0 / (40 * 1440)).epsilon(1e-12));
  CHECK(rejected_argument([&] { laser.beam_angle_rad(1081); }) == "beam_index");
}

TEST_CASE("a pixel ray that overflows is named with the camera matrix it comes from", "[EQ-2.31][bad-input]") {
  Mat3 K;
  K << 1e308, 0, 320, 0, 500, 240, 0, 0, 1;  // fx·fy overflows: K's inverse is not finite
  // Refused here, under K, not returned to be rejected further on as the caller's ray_c.
  const std::string message = fovx::test::rejection_message([&] { ray_c_from_pixel(K, Vec2(100, 100)); });
  CHECK_THAT(message, Catch::StartsWith("argument 'ray_c'") && Catch::Contains("K"));
}

TEST_CASE("a far point in front of the camera projects onto the pixel of its direction", "[EQ-2.31][bad-input]") {
  // K·p_c overflows for p_c near the largest double although K·p_c/z_c is an ordinary pixel: scaled by
  // a power of two first, the far point gives the pixel of any point on its ray.
  Mat3 K;
  K << 580, 0, 319.5, 0, 560, 239.5, 0, 0, 1;
  const auto far = project_camera_point(K, Vec3(1e308, -5e307, 1e308));
  REQUIRE(far.has_value());
  CHECK(far->x() == Approx(580 + 319.5).epsilon(1e-15));
  CHECK(far->y() == Approx(-280 + 239.5).epsilon(1e-15));
  CHECK_FALSE(project_camera_point(K, Vec3(1e308, 0, -1e308)).has_value());
  // A direction whose pixel itself lies beyond the doubles is still rejected, naming K and p_c.
  CHECK_THAT(fovx::test::rejection_message([&] { project_camera_point(K, Vec3(1e308, 0, 1e-10)); }),
             Catch::StartsWith("argument 'q_px'") && Catch::Contains("p_c"));
}
