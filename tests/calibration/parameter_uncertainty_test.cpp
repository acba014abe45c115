// The calibration's own standard deviations (ALG-calibration-uncertainty): the covariance formula on a
// straight-line fit worked by hand, its scaling laws, and the spread of repeated calibrations.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "fovx/calibration/parameter_uncertainty.hpp"
#include "support/calibration_views.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;

namespace {

// The image noise of the calibration study (tools/bench/calibration_study.cpp; its laser noise left
// out): every corner moved by independent normal errors of sigma_px in u and v.
std::vector<CalibrationView> with_corner_noise(std::vector<CalibrationView> views, double sigma_px, Rng& rng) {
  for (auto& v : views) {
    for (Vec2* q : {&v.a_px, &v.b_px, &v.c_px}) *q += sigma_px * Vec2(rng.standard_normal(), rng.standard_normal());
  }
  return views;
}

}  // namespace

TEST_CASE("the covariance of a straight-line fit through four points, by hand", "[ALG-calibration-uncertainty][analytic]") {
  // y = a + b·x at x = 0, 1, 2, 3: JᵀJ = [[4, 6], [6, 14]], det 20, (JᵀJ)⁻¹ = [[14, −6], [−6, 4]] / 20;
  // residuals (1, −1, −1, 1): s² = 4 / (4 − 2) = 2, so Σ = [[1.4, −0.6], [−0.6, 0.4]].
  Eigen::MatrixXd J(4, 2);
  J << 1, 0, 1, 1, 1, 2, 1, 3;
  const Eigen::VectorXd r = (Eigen::VectorXd(4) << 1, -1, -1, 1).finished();
  const Eigen::MatrixXd sigma = least_squares_covariance(J, r);
  const Eigen::Matrix2d expected = (Eigen::Matrix2d() << 1.4, -0.6, -0.6, 0.4).finished();
  CHECK((sigma - expected).cwiseAbs().maxCoeff() < 1e-14);  // a 2 × 2 solve, rounding only
}

TEST_CASE("the covariance rejects too few residuals, a rank-deficient Jacobian and NaN", "[ALG-calibration-uncertainty][analytic]") {
  Eigen::MatrixXd J(3, 2);
  J << 1, 2, 1, 2, 1, 2;  // the second column twice the first: b is not determined apart from a
  const Eigen::VectorXd r = Eigen::VectorXd::Ones(3);
  CHECK(test::rejected_argument([&] { least_squares_covariance(J, r); }) == "J");
  CHECK(test::rejected_argument([&] { least_squares_covariance(J.topRows(2), r.head(2)); }) == "J");
  CHECK(test::rejected_argument([&] { least_squares_covariance(J, Eigen::VectorXd::Ones(2)); }) == "residuals");
  Eigen::VectorXd bad = r;
  bad(1) = std::numeric_limits<double>::quiet_NaN();
  CHECK(test::rejected_argument([&] { least_squares_covariance(Eigen::MatrixXd::Identity(3, 2), bad); }) == "residuals");
}

TEST_CASE("residuals scaled by c scale the covariance by c², and parameters rescaled by D give D⁻¹ΣD⁻¹",
          "[ALG-calibration-uncertainty][property]") {
  rc::prop("random full-rank Jacobians", [] {
    const int m = *rc::gen::inRange(4, 12), n = *rc::gen::inRange(1, 4);
    Rng rng(*rc::gen::inRange(0u, 100000u));
    Eigen::MatrixXd J(m, n);
    for (double& x : J.reshaped()) x = rng.standard_normal();
    Eigen::VectorXd r(m);
    for (double& x : r) x = rng.standard_normal();
    RC_PRE(Eigen::JacobiSVD<Eigen::MatrixXd>(J).singularValues().minCoeff() > 0.1);
    const double c = *test::uniform(0.1, 10.0);
    Eigen::VectorXd d(n);
    for (double& x : d) x = *test::uniform(0.2, 5.0);
    const Eigen::MatrixXd sigma = least_squares_covariance(J, r);
    const double scale = sigma.cwiseAbs().maxCoeff();
    RC_ASSERT((least_squares_covariance(J, c * r) - c * c * sigma).cwiseAbs().maxCoeff() < 1e-9 * c * c * scale);
    const Eigen::MatrixXd rescaled = least_squares_covariance(J * d.asDiagonal(), r);
    const Eigen::MatrixXd expected = d.cwiseInverse().asDiagonal() * sigma * d.cwiseInverse().asDiagonal();
    RC_ASSERT((rescaled - expected).cwiseAbs().maxCoeff() < 1e-9 * expected.cwiseAbs().maxCoeff());
  });
}

TEST_CASE("exact views leave no spread, and fewer than six views are rejected", "[ALG-calibration-uncertainty][analytic]") {
  Rng rng(5);
  const Mat3 K = test::vga_camera_matrix();
  const Mat4 truth = test::bracket_mounting();
  const auto views = test::random_views(K, truth, 10, rng);
  const CalibrationUncertainty u = calibration_uncertainty(views, K, truth);
  // Residuals are rounding (1e-13 px); nothing larger may appear in s².
  CHECK(u.sigma_rotation_vector_rad.maxCoeff() < 1e-10);
  CHECK(u.sigma_translation_m.maxCoeff() < 1e-10);
  CHECK(test::rejected_argument(
            [&] { calibration_uncertainty(std::vector<CalibrationView>(views.begin(), views.begin() + 5), K, truth); }) == "views");
}

TEST_CASE("the standard deviations of one calibration match the spread of 200 calibrations within a factor 1.5",
          "[ALG-calibration-uncertainty][property]") {
  // The same 12 target poses, fresh corner noise of 0.5 px each run; each run solved from the truth and
  // its σ estimated. The factor: Gauss–Markov assumes independent residuals of one variance; here a
  // residual's variance is σ_q²((1 − λ)² + λ²) with λ ∈ [0.3, 0.7] where E lies on its leg (±8 % in σ),
  // and the apex couples the two residuals of a view (correlation ≤ 0.5, ≤ √1.5 = 1.22 in σ either way);
  // with 200 runs a sample standard deviation is within ±15 % at three standard errors.
  // 1.08 · 1.22 · 1.15 ≈ 1.5.
  Rng rng(2016);
  const Mat3 K = test::vga_camera_matrix();
  const Mat4 truth = test::bracket_mounting();
  const auto exact = test::random_views(K, truth, 12, rng);
  constexpr int kRuns = 200;
  Eigen::Matrix<double, 6, kRuns> solutions;
  Eigen::Matrix<double, 6, 1> predicted_variance = Eigen::Matrix<double, 6, 1>::Zero();
  for (int run = 0; run < kRuns; ++run) {
    const auto views = with_corner_noise(exact, 0.5, rng);
    const CalibrationResult r = solve_extrinsics(views, K, truth);
    solutions.col(run) = rotation_vector_from_transform(r.T_c_from_l);
    const CalibrationUncertainty u = calibration_uncertainty(views, K, r.T_c_from_l);
    predicted_variance += u.covariance.diagonal() / kRuns;
  }
  const Eigen::Matrix<double, 6, 1> mean = solutions.rowwise().mean();
  const Eigen::Matrix<double, 6, 1> spread = ((solutions.colwise() - mean).array().square().rowwise().sum() / (kRuns - 1)).sqrt();
  for (int k = 0; k < 6; ++k) {
    const double ratio = std::sqrt(predicted_variance(k)) / spread(k);
    INFO("parameter " << k << ": predicted " << std::sqrt(predicted_variance(k)) << ", spread " << spread(k));
    CHECK(ratio > 1 / 1.5);
    CHECK(ratio < 1.5);
  }
}

TEST_CASE("a corner 10³⁰⁸ px away leaves the Jacobian and the spread finite", "[ALG-calibration-uncertainty][bad-input]") {
  Rng rng(5);
  const Mat3 K = test::vga_camera_matrix();
  const Mat4 truth = test::bracket_mounting();
  auto views = test::random_views(K, truth, 10, rng);
  // The line through a far a and an ordinary b is as defined as any: before, the distance's cross
  // product overflowed and the Jacobian was rejected although every residual has a value.
  views[3].a_px = Vec2(1e308, 0.0);
  const CalibrationUncertainty u = calibration_uncertainty(views, K, truth);
  CHECK(u.covariance.allFinite());
  CHECK((u.covariance.diagonal().array() >= 0.0).all());
}

TEST_CASE("a Jacobian of too low rank names the inputs it comes from", "[ALG-calibration-uncertainty][bad-input]") {
  Rng rng(5);
  Mat3 K = test::vga_camera_matrix();
  const Mat4 truth = test::bracket_mounting();
  const auto views = test::random_views(K, truth, 10, rng);
  K(0, 0) = 5e-324;  // every projected u is the principal point's: x's effect on the residuals is lost
  const std::string message = test::rejection_message([&] { calibration_uncertainty(views, K, truth); });
  CHECK_THAT(message, Catch::StartsWith("argument 'J'") && Catch::Contains("rank") && Catch::Contains("K, T_c_from_l"));
}
