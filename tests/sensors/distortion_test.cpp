// spec: EQ-2.32 … EQ-2.38, ALG-distort, ALG-undistort, ALG-opencv-distortion, ERR-2.12, ERR-2.13
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "fovx/sensors/distortion.hpp"
#include "fovx/sensors/presets.hpp"
#include "fovx/sensors/printed_forms.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;
using fovx::test::max_abs_difference;
using fovx::test::rejected_argument;
using fovx::test::uniform;

namespace {

const double kFocal = 580.0;
const Vec2 kPrincipal(319.5, 239.5);

// Realistic coefficients for a 580 px lens: up to about 30 px of barrel distortion in the corners.
rc::Gen<OpenCvDistortion> realistic_opencv_distortion() {
  return rc::gen::apply(
      [](double k1, double k2, double p1, double p2, double k3) {
        return OpenCvDistortion{k1, k2, p1, p2, k3};
      },
      uniform(-0.3, 0.1), uniform(-0.1, 0.1), uniform(-2e-3, 2e-3), uniform(-2e-3, 2e-3), uniform(-0.05, 0.05));
}

rc::Gen<Vec2> pixel_in_dmk_image() {
  return rc::gen::apply([](double u, double v) { return Vec2(u, v); }, uniform(0, 639), uniform(0, 479));
}

// cv::projectPoints of a camera-frame point, as the independent oracle of distort.
Vec2 opencv_projection(const OpenCvDistortion& d, const Vec3& p_c) {
  const cv::Matx33d K(kFocal, 0, kPrincipal.x(), 0, kFocal, kPrincipal.y(), 0, 0, 1);
  const std::vector<cv::Point3d> object{{p_c.x(), p_c.y(), p_c.z()}};
  std::vector<cv::Point2d> image;
  cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, std::vector<double>{d.k1, d.k2, d.p1, d.p2, d.k3}, image);
  return Vec2(image[0].x, image[0].y);
}

}  // namespace

TEST_CASE("centring and radius by hand", "[EQ-2.32][EQ-2.33][analytic]") {
  CHECK(centred_image_point(Vec2(322.5, 243.5), kPrincipal) == Vec2(3, 4));
  CHECK(image_radius_px(Vec2(3, 4)) == 5.0);
  CHECK(rejected_argument([] { centred_image_point(Vec2(0, INFINITY), Vec2(0, 0)); }) == "q_px");
}

TEST_CASE("the radius is invariant under rotation about the principal point", "[EQ-2.32][EQ-2.33][property]") {
  rc::prop("r(R·(q − H)) = r(q − H)", [] {
    const Vec2 q = *pixel_in_dmk_image();
    const double a = *uniform(-3.2, 3.2);
    const Eigen::Rotation2Dd rotation(a);
    const Vec2 centred = centred_image_point(q, kPrincipal);
    RC_ASSERT(std::abs(image_radius_px(rotation * centred) - image_radius_px(centred)) < 1e-12);
  });
}

TEST_CASE("distortion components by hand", "[EQ-2.34][EQ-2.35][EQ-2.36][EQ-2.37][EQ-2.38][analytic]") {
  DistortionCoefficients k;
  k.A1 = 1e-6;
  k.r0_px = 100;
  const Vec2 q(300, 400);  // r = 500
  // Δq_sym = q·A1·(r² − r0²) = (300, 400)·1e-6·(250000 − 10000) = (72, 96).
  CHECK(max_abs_difference(radial_distortion_px(k, q), Vec2(72, 96)) < 1e-12);
  CHECK(max_abs_difference(radial_distortion_px(k, Vec2(60, 80)), Vec2(0, 0)) < 1e-15);  // r = r0
  DistortionCoefficients b;
  b.B1 = 1e-5;
  b.B2 = 2e-5;
  // Δx = B1(r² + 2x²) + 2B2·xy = 1e-5·430000 + 2·2e-5·120000 = 4.3 + 4.8; Δy = B2(r² + 2y²) + 2B1·xy = 11.4 + 2.4.
  CHECK(max_abs_difference(decentering_distortion_px(b, q), Vec2(9.1, 13.8)) < 1e-12);
  DistortionCoefficients c;
  c.C1 = 1e-3;
  c.C2 = -2e-3;
  CHECK(max_abs_difference(affine_distortion_px(c, q), Vec2(0.3 - 0.8, 0)) < 1e-15);
  DistortionCoefficients all = k;
  all.B1 = b.B1;
  all.B2 = b.B2;
  all.C1 = c.C1;
  all.C2 = c.C2;
  CHECK(max_abs_difference(distortion_px(all, q), Vec2(72 + 9.1 - 0.5, 96 + 13.8)) < 1e-12);
  CHECK(observed_centred_point(q, Vec2(1, -2)) == Vec2(301, 398));
}

TEST_CASE("each group of coefficients acts alone and linearly, and radial distortion turns with the image",
          "[EQ-2.34][EQ-2.35][EQ-2.36][EQ-2.37][EQ-2.38][property]") {
  // Through distortion_px only: a component reading another group's coefficients, a coefficient
  // entering squared, or a radial term that is not symmetric about H fails here (adding the three
  // component functions, as before, only restated eq. 2.38's definition).
  rc::prop("Δq(k) = Δq(k_A) + Δq(k_B) + Δq(k_C); Δq(λ·k_B) = λ·Δq(k_B); Δq_sym(R·q) = R·Δq_sym(q)", [] {
    const DistortionCoefficients k{*uniform(-1e-6, 1e-6), *uniform(-1e-12, 1e-12), *uniform(-1e-18, 1e-18), *uniform(0, 300),
                                   *uniform(-1e-5, 1e-5), *uniform(-1e-5, 1e-5),   *uniform(-1e-3, 1e-3),   *uniform(-1e-3, 1e-3)};
    const Vec2 q = centred_image_point(*pixel_in_dmk_image(), kPrincipal);
    DistortionCoefficients radial_only, decentering_only, affine_only;
    radial_only.A1 = k.A1, radial_only.A2 = k.A2, radial_only.A3 = k.A3, radial_only.r0_px = k.r0_px;
    decentering_only.B1 = k.B1, decentering_only.B2 = k.B2;
    affine_only.C1 = k.C1, affine_only.C2 = k.C2;
    const Vec2 parts = distortion_px(radial_only, q) + distortion_px(decentering_only, q) + distortion_px(affine_only, q);
    RC_ASSERT(max_abs_difference(distortion_px(k, q), parts) < 1e-12);
    const double lambda = *uniform(-3, 3);
    DistortionCoefficients scaled = decentering_only;
    scaled.B1 *= lambda, scaled.B2 *= lambda;
    RC_ASSERT(max_abs_difference(distortion_px(scaled, q), lambda * distortion_px(decentering_only, q)) < 1e-12);
    scaled = affine_only;
    scaled.C1 *= lambda, scaled.C2 *= lambda;
    RC_ASSERT(max_abs_difference(distortion_px(scaled, q), lambda * distortion_px(affine_only, q)) < 1e-12);
    const double turn = *uniform(-3.1, 3.1);
    const Eigen::Rotation2Dd R(turn);
    RC_ASSERT(max_abs_difference(distortion_px(radial_only, R * q), R * distortion_px(radial_only, q)) < 1e-9);
    RC_ASSERT(distortion_px(DistortionCoefficients{}, q) == Vec2::Zero());
    const Vec2 radial = radial_distortion_px(k, q);
    RC_ASSERT(std::abs(radial.x() * q.y() - radial.y() * q.x()) < 1e-9);
    RC_ASSERT(max_abs_difference(observed_centred_point(q, distortion_px(k, q)) - distortion_px(k, q), q) < 1e-12);
  });
}

TEST_CASE("printed eq. 2.37 is not Brown's decentering distortion", "[ERR-2.13][analytic]") {
  DistortionCoefficients b;
  b.B1 = 1e-5;
  const Vec2 q(300, 0);  // on the x axis the printed 2xy term vanishes where Brown has 2x²
  CHECK(max_abs_difference(decentering_distortion_px(b, q), Vec2(1e-5 * 3 * 90000, 0)) < 1e-12);
  CHECK(max_abs_difference(printed::decentering_distortion_eq_2_37(b, q), Vec2(1e-5 * 90000, 0)) < 1e-12);
}

TEST_CASE("distort and undistort by hand", "[ALG-distort][ALG-undistort][ERR-2.12][analytic]") {
  DistortionCoefficients k;
  k.A1 = 1e-6;
  // The ideal point 100 px right of H moves outwards by 100·1e-6·100² = 1 px.
  CHECK(max_abs_difference(distort(k, kPrincipal, kPrincipal + Vec2(100, 0)), kPrincipal + Vec2(101, 0)) < 1e-12);
  // Undistorting 101 px solves x + 1e-6·x³ = 101, i.e. x = 100 exactly.
  CHECK(max_abs_difference(undistort(k, kPrincipal, kPrincipal + Vec2(101, 0)), kPrincipal + Vec2(100, 0)) < 1e-9);
  DistortionCoefficients wild;
  wild.A1 = 1e-4;  // 4 px² · 1e-4 … far beyond any lens: the iteration diverges at the image corner
  CHECK(rejected_argument([&] { undistort(wild, kPrincipal, Vec2(639, 479)); }) == "q_observed_px");
}

TEST_CASE("a non-finite point is rejected under the name of the point given, ideal or observed", "[ALG-distort][ALG-undistort][analytic]") {
  const DistortionCoefficients k;
  CHECK(rejected_argument([&] { distort(k, kPrincipal, Vec2(NAN, 0)); }) == "q_ideal_px");
  CHECK(rejected_argument([&] { undistort(k, kPrincipal, Vec2(0, -INFINITY)); }) == "q_observed_px");
  CHECK(rejected_argument([&] { distort(k, Vec2(NAN, 0), Vec2(1, 1)); }) == "principal_point_px");
}

TEST_CASE("undistort inverts distort over the whole image", "[ALG-distort][ALG-undistort][property]") {
  rc::prop("|undistort(distort(q)) − q| < 1e-6 px for realistic coefficients", [] {
    const DistortionCoefficients k = distortion_from_opencv(*realistic_opencv_distortion(), kFocal);
    const Vec2 q = *pixel_in_dmk_image();
    RC_ASSERT(max_abs_difference(undistort(k, kPrincipal, distort(k, kPrincipal, q)), q) < 1e-6);
    RC_ASSERT(max_abs_difference(distort(DistortionCoefficients{}, kPrincipal, q), q) < 1e-12);
  });
}

TEST_CASE("OpenCV conversion by hand and where it does not exist", "[ALG-opencv-distortion][analytic]") {
  const DistortionCoefficients k = distortion_from_opencv({-0.29, 0.1, 1e-3, -2e-3, 0.01}, 500.0);
  CHECK(k.A1 == Approx(-0.29 / 250000).epsilon(1e-15));
  CHECK(k.A2 == Approx(0.1 / 6.25e10).epsilon(1e-15));
  CHECK(k.A3 == Approx(0.01 / 1.5625e16).epsilon(1e-15));
  CHECK(k.B1 == Approx(-2e-3 / 500).epsilon(1e-15));
  CHECK(k.B2 == Approx(1e-3 / 500).epsilon(1e-15));
  DistortionCoefficients balanced = k;
  balanced.r0_px = 200;
  CHECK_FALSE(opencv_from_distortion(balanced, 500.0).has_value());
}

TEST_CASE("distort agrees with cv::projectPoints and undistort with cv::undistortPoints",
          "[ALG-opencv-distortion][ALG-distort][ALG-undistort][property]") {
  rc::prop("OpenCV is the independent oracle within 1e-6 px", [] {
    const OpenCvDistortion cv_coefficients = *realistic_opencv_distortion();
    const DistortionCoefficients k = distortion_from_opencv(cv_coefficients, kFocal);
    const auto back = opencv_from_distortion(k, kFocal);
    RC_ASSERT(back.has_value());
    RC_ASSERT(std::abs(back->k1 - cv_coefficients.k1) < 1e-15);
    RC_ASSERT(std::abs(back->p2 - cv_coefficients.p2) < 1e-17);
    const Vec3 p_c(*uniform(-0.55, 0.55), *uniform(-0.41, 0.41), 1.0);
    const Vec2 ideal = kPrincipal + kFocal * Vec2(p_c.x(), p_c.y());
    const Vec2 observed = distort(k, kPrincipal, ideal);
    RC_ASSERT(max_abs_difference(observed, opencv_projection(cv_coefficients, p_c)) < 1e-6);

    const cv::Matx33d K(kFocal, 0, kPrincipal.x(), 0, kFocal, kPrincipal.y(), 0, 0, 1);
    std::vector<cv::Point2d> undistorted;
    cv::undistortPoints(
        std::vector<cv::Point2d>{{observed.x(), observed.y()}}, undistorted, K,
        std::vector<double>{cv_coefficients.k1, cv_coefficients.k2, cv_coefficients.p1, cv_coefficients.p2, cv_coefficients.k3},
        cv::noArray(), K, cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-14));
    RC_ASSERT(max_abs_difference(undistort(k, kPrincipal, observed), Vec2(undistorted[0].x, undistorted[0].y)) < 1e-6);
  });
}

TEST_CASE("a distortion that overflows names the coefficients and the point it comes from", "[ALG-distort][bad-input]") {
  DistortionCoefficients k;
  k.A1 = 1e308;  // A1·r²·q for q = (−310, −220) px is beyond the largest double
  const std::string message = test::rejection_message([&] { distort(k, Vec2(320, 240), Vec2(10, 20)); });
  CHECK_THAT(message, Catch::StartsWith("argument 'distortion_px'") && Catch::Contains("A1") && Catch::Contains("q_ideal_px"));
  const std::string centred = test::rejection_message([&] { distortion_px(k, Vec2(-310, -220)); });
  CHECK_THAT(centred, Catch::Contains("A1") && Catch::Contains("q_ideal_centred_px"));
}

TEST_CASE("a focal length so small that the coefficients overflow is named as the focal length", "[ALG-opencv-distortion][bad-input]") {
  // k1/f² for f = 5e-324 px is beyond the doubles: once the conversion's -inf surfaced as A1.
  const OpenCvDistortion cv{-0.08, 0.02, 0.001, -0.0005, 0.0};
  CHECK(test::rejected_argument([&] { distortion_from_opencv(cv, 5e-324); }) == "focal_length_px");
  CHECK(test::rejected_argument([&] { distortion_from_opencv(cv, 5e-324, "fx_px"); }) == "fx_px");
  CHECK(test::rejected_argument([&] { distortion_from_opencv(cv, 1e-50); }) == "(nothing rejected)");  // f⁶ = 1e-300
}

TEST_CASE("the distortion of a point centred on a far principal point names the principal point", "[ALG-distort][bad-input]") {
  DistortionCoefficients k;
  k.A1 = 1e-6;
  const std::string message = test::rejection_message([&] { distort(k, Vec2(1e308, 240), Vec2(10, 20)); });
  CHECK_THAT(message, Catch::StartsWith("argument 'distortion_px'") && Catch::Contains("principal_point_px"));
}
