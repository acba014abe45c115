// The calibration cost (EQ-3.2) and the Levenberg–Marquardt solver on exact synthetic views.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <functional>

#include "fovx/calibration/calibration_errors.hpp"
#include "fovx/calibration/extrinsic_solver.hpp"
#include "support/calibration_views.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"
#include "support/tolerances.hpp"

using namespace fovx;

namespace {

double rotation_error_deg(const Mat4& a, const Mat4& b) { return calibration_errors(a, b).rotation_angle_deg; }

}  // namespace

TEST_CASE("the cost of one view by hand", "[EQ-3.2][analytic]") {
  // Camera = laser frame, f = 100 px, centre (200, 150); E = (0, 0, 2) and F = (0, 0, 4) both project
  // to (200, 150). ab is the vertical x = 100 from (100, 0) down to (100, 300); ac runs from (100, 0) to
  // (300, 300) and passes through (200, 150).
  Mat3 K;
  K << 100, 0, 200, 0, 100, 150, 0, 0, 1;
  const CalibrationView v{Vec2(100, 0), Vec2(100, 300), Vec2(300, 300), Vec3(0, 0, 2), Vec3(0, 0, 4)};
  const Eigen::VectorXd r = calibration_residuals({v}, K, Mat4::Identity());
  // (b − a) × (e − a) = (0, 300) × (100, 150) = 0·150 − 300·100 = −30000, over |ab| = 300: −100 px.
  CHECK(r(0) == fovx::test::near_exact(-100.0));
  CHECK(r(1) == Approx(0.0).margin(1e-9));  // f lies on ac
  CHECK(calibration_cost_printed({v}, K, Mat4::Identity()) == fovx::test::near_exact(100.0 * 100.0));
  const CalibrationView behind{Vec2(100, 0), Vec2(100, 300), Vec2(300, 300), Vec3(0, 0, -2), Vec3(0, 0, 4)};
  CHECK(test::rejected_argument([&] { calibration_residuals({behind}, K, Mat4::Identity()); }) == "T_c_from_l");
}

TEST_CASE("a non-finite corner or point is rejected under its view's index and its own name", "[EQ-3.2][analytic]") {
  Mat3 K;
  K << 100, 0, 200, 0, 100, 150, 0, 0, 1;
  const CalibrationView good{Vec2(100, 0), Vec2(100, 300), Vec2(300, 300), Vec3(0, 0, 2), Vec3(0, 0, 4)};
  const auto rejected_with = [&](const std::function<void(CalibrationView&)>& spoil) {
    std::vector<CalibrationView> views{good, good};
    spoil(views[1]);
    return test::rejected_argument([&] { calibration_residuals(views, K, Mat4::Identity()); });
  };
  // c is the second point of the line ac, where the distance of EQ-3.1 would call it b.
  CHECK(rejected_with([](CalibrationView& v) { v.c_px.x() = NAN; }) == "views[1].c_px");
  CHECK(rejected_with([](CalibrationView& v) { v.a_px.y() = INFINITY; }) == "views[1].a_px");
  CHECK(rejected_with([](CalibrationView& v) { v.b_px.x() = NAN; }) == "views[1].b_px");
  CHECK(rejected_with([](CalibrationView& v) { v.F_l_m.z() = NAN; }) == "views[1].F_l_m");
}

TEST_CASE("the printed cost lies between our cost and twice it, and both vanish at the truth", "[ERR-3.4][analytic]") {
  Rng rng(3);
  const Mat3 K = test::vga_camera_matrix();
  const Mat4 truth = test::bracket_mounting();
  const auto views = test::random_views(K, truth, 10, rng);
  CHECK(calibration_cost_printed(views, K, truth) == Approx(0.0).margin(1e-12));
  CHECK(calibration_residuals(views, K, truth).squaredNorm() == Approx(0.0).margin(1e-12));
  const Mat4 off = test::bracket_mounting(3.0, 0.0, -1.0);
  const double ours = calibration_residuals(views, K, off).squaredNorm();
  const double printed = calibration_cost_printed(views, K, off);
  CHECK(ours > 1.0);
  CHECK(printed >= ours);
  CHECK(printed <= 2.0 * ours);
}

TEST_CASE("the cost does not depend on the order of the views", "[EQ-3.2][property]") {
  rc::prop("random views, a random mounting to evaluate", [] {
    Rng rng(*rc::gen::inRange(0u, 100000u));
    const Mat3 K = test::vga_camera_matrix();
    auto views = test::random_views(K, test::bracket_mounting(), 8, rng);
    const Mat4 T = test::bracket_mounting(*test::uniform(-5, 5), *test::uniform(-5, 5), *test::uniform(-5, 5));
    const double cost = calibration_cost_printed(views, K, T);
    const double ours = calibration_residuals(views, K, T).squaredNorm();
    std::reverse(views.begin(), views.end());
    RC_ASSERT(std::abs(calibration_cost_printed(views, K, T) - cost) <= 1e-9 * std::max(1.0, cost));
    RC_ASSERT(std::abs(calibration_residuals(views, K, T).squaredNorm() - ours) <= 1e-9 * std::max(1.0, ours));
    RC_ASSERT(ours <= cost + 1e-9 && cost <= 2 * ours + 1e-9);
  });
}

TEST_CASE("a non-finite initial mounting is rejected as initial, not as the cost's T_c_from_l", "[ALG-calibration-solver][analytic]") {
  Rng rng(11);
  const Mat3 K = test::vga_camera_matrix();
  const auto views = test::random_views(K, test::bracket_mounting(), 6, rng);
  Mat4 initial = Mat4::Identity();
  initial(1, 1) = NAN;
  CHECK(test::rejected_argument([&] { solve_extrinsics(views, K, initial); }) == "initial");
}

TEST_CASE("exact views give the true mounting from the thesis's zero start", "[ALG-calibration-solver][analytic]") {
  Rng rng(11);
  const Mat3 K = test::vga_camera_matrix();
  const Mat4 truth = test::bracket_mounting();
  const auto views = test::random_views(K, truth, 12, rng);
  const CalibrationResult r = solve_extrinsics(views, K, Mat4::Identity());
  INFO("cost " << r.cost << " after " << r.iterations << " iterations");
  CHECK((r.T_c_from_l.topRightCorner<3, 1>() - truth.topRightCorner<3, 1>()).norm() < 1e-6);
  CHECK(rotation_error_deg(r.T_c_from_l, truth) < 1e-5);
  CHECK(r.rms_residual_px < 1e-6);
  CHECK_FALSE(r.likely_local_minimum);
  CHECK(test::rejected_argument(
            [&] { solve_extrinsics(std::vector<CalibrationView>(views.begin(), views.begin() + 5), K, Mat4::Identity()); }) == "views");
}

TEST_CASE("exact views give the true mounting from any start within 15° and 0.15 m, in any order", "[ALG-calibration-solver][property]") {
  rc::prop("random mountings, views and starts", [] {
    Rng rng(*rc::gen::inRange(0u, 100000u));
    const Mat3 K = test::vga_camera_matrix();
    const Mat4 truth = test::bracket_mounting(*test::uniform(-5, 5), *test::uniform(-5, 5), *test::uniform(-5, 5));
    auto views = test::random_views(K, truth, 10, rng);
    Eigen::Matrix<double, 6, 1> start = rotation_vector_from_transform(truth);
    const Vec3 turn = *test::vec3_in(-1, 1), shift = *test::vec3_in(-1, 1);
    start.head<3>() += (15.0 * M_PI / 180.0 / std::sqrt(3.0)) * turn;
    start.tail<3>() += (0.15 / std::sqrt(3.0)) * shift;
    if (*rc::gen::arbitrary<bool>()) std::reverse(views.begin(), views.end());
    const CalibrationResult r = solve_extrinsics(views, K, transform_from_rotation_vector(start));
    RC_ASSERT((r.T_c_from_l.topRightCorner<3, 1>() - truth.topRightCorner<3, 1>()).norm() < 1e-5);
    RC_ASSERT(rotation_error_deg(r.T_c_from_l, truth) < 1e-4);
  });
}

TEST_CASE("a laser point whose image overflows is named as one of the views", "[EQ-3.2][bad-input]") {
  Mat3 K;
  K << 100, 0, 200, 0, 100, 150, 0, 0, 1;
  const CalibrationView huge{Vec2(100, 0), Vec2(100, 300), Vec2(300, 300), Vec3(1e308, 0, 2), Vec3(0, 0, 4)};
  // The view's point, not the distance helper's parameter e that its projection overflows into.
  const std::string message = test::rejection_message([&] { calibration_residuals({huge}, K, Mat4::Identity()); });
  CHECK_THAT(message, Catch::StartsWith("argument 'views'") && Catch::Contains("E_l_m"));
}
