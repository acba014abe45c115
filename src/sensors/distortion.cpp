#include "fovx/sensors/distortion.hpp"

#include <cmath>
#include <sstream>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {
namespace {

void require_coefficients(const DistortionCoefficients& k) {
  for (auto [value, name] : {std::pair{k.A1, "A1"}, {k.A2, "A2"}, {k.A3, "A3"}, {k.B1, "B1"}, {k.B2, "B2"}, {k.C1, "C1"}, {k.C2, "C2"}}) {
    require_finite(value, name);
  }
  require_non_negative(k.r0_px, "r0_px");
}

// The components without input checks, shared by the public functions and the iteration of undistort.
Vec2 radial(const DistortionCoefficients& k, const Vec2& q) {
  const double r2 = q.squaredNorm(), r02 = k.r0_px * k.r0_px;
  return (k.A1 * (r2 - r02) + k.A2 * (r2 * r2 - r02 * r02) + k.A3 * (r2 * r2 * r2 - r02 * r02 * r02)) * q;
}

Vec2 decentering(const DistortionCoefficients& k, const Vec2& q) {
  const double x = q.x(), y = q.y(), r2 = q.squaredNorm();
  return Vec2(k.B1 * (r2 + 2 * x * x) + 2 * k.B2 * x * y, k.B2 * (r2 + 2 * y * y) + 2 * k.B1 * x * y);
}

Vec2 affine(const DistortionCoefficients& k, const Vec2& q) { return Vec2(k.C1 * q.x() + k.C2 * q.y(), 0.0); }

Vec2 total_distortion(const DistortionCoefficients& k, const Vec2& q) { return radial(k, q) + decentering(k, q) + affine(k, q); }

}  // namespace

Vec2 centred_image_point(const Vec2& q_px, const Vec2& principal_point_px) {
  require_finite(q_px, "q_px");
  require_finite(principal_point_px, "principal_point_px");
  return q_px - principal_point_px;
}

double image_radius_px(const Vec2& q_centred_px) {
  require_finite(q_centred_px, "q_centred_px");
  return q_centred_px.norm();
}

Vec2 observed_centred_point(const Vec2& q_ideal_centred_px, const Vec2& distortion_px) {
  require_finite(q_ideal_centred_px, "q_ideal_centred_px");
  require_finite(distortion_px, "distortion_px");
  return q_ideal_centred_px + distortion_px;
}

Vec2 radial_distortion_px(const DistortionCoefficients& k, const Vec2& q_centred_px) {
  require_coefficients(k);
  require_finite(q_centred_px, "q_centred_px");
  return radial(k, q_centred_px);
}

Vec2 decentering_distortion_px(const DistortionCoefficients& k, const Vec2& q_centred_px) {
  require_coefficients(k);
  require_finite(q_centred_px, "q_centred_px");
  return decentering(k, q_centred_px);
}

Vec2 affine_distortion_px(const DistortionCoefficients& k, const Vec2& q_centred_px) {
  require_coefficients(k);
  require_finite(q_centred_px, "q_centred_px");
  return affine(k, q_centred_px);
}

Vec2 distortion_px(const DistortionCoefficients& k, const Vec2& q_ideal_centred_px) {
  require_coefficients(k);
  require_finite(q_ideal_centred_px, "q_ideal_centred_px");
  const Vec2 d = total_distortion(k, q_ideal_centred_px);
  require_finite_result(d, "distortion_px", "A1, A2, A3, B1, B2, C1, C2, r0_px and q_ideal_centred_px");
  return d;
}

Vec2 distort(const DistortionCoefficients& k, const Vec2& principal_point_px, const Vec2& q_ideal_px) {
  require_coefficients(k);
  require_finite(q_ideal_px, "q_ideal_px");
  const Vec2 q = centred_image_point(q_ideal_px, principal_point_px);
  require_finite_result(q, "q_ideal_px - principal_point_px", "q_ideal_px and principal_point_px");
  const Vec2 d = total_distortion(k, q);
  require_finite_result(
      d, "distortion_px",
      "A1, A2, A3, B1, B2, C1, C2, r0_px, for a camera its k1, k2, k3, p1, p2 over powers of fx_px, and q_ideal_px - principal_point_px");
  const Vec2 q_observed = principal_point_px + observed_centred_point(q, d);
  require_finite_result(q_observed, "q_observed_px", "principal_point_px, q_ideal_px and its distortion");
  return q_observed;
}

Vec2 undistort(const DistortionCoefficients& k, const Vec2& principal_point_px, const Vec2& q_observed_px,
               const UndistortCriterion& criterion) {
  require_coefficients(k);
  require_positive(criterion.step_tolerance_px, "step_tolerance_px");
  if (criterion.max_iterations < 1) throw InvalidArgument("max_iterations", "must be at least 1");
  require_finite(q_observed_px, "q_observed_px");
  const Vec2 observed = centred_image_point(q_observed_px, principal_point_px);
  Vec2 ideal = observed;
  for (int i = 0; i < criterion.max_iterations; ++i) {
    const Vec2 next = observed - total_distortion(k, ideal);
    const double step = (next - ideal).norm();
    ideal = next;
    if (step < criterion.step_tolerance_px) return principal_point_px + ideal;
    if (!std::isfinite(step)) break;
  }
  std::ostringstream reason;
  reason << "undistortion did not converge to " << criterion.step_tolerance_px << " px within " << criterion.max_iterations
         << " iterations (the distortion by A1, A2, A3, B1, B2, C1, C2 and r0_px is too strong this far from H, the"
         << " principal_point_px)";
  throw InvalidArgument("q_observed_px", reason.str());
}

DistortionCoefficients distortion_from_opencv(const OpenCvDistortion& cv, double focal_length_px, std::string_view focal_length_name) {
  require_positive(focal_length_px, focal_length_name);
  for (auto [value, name] : {std::pair{cv.k1, "k1"}, {cv.k2, "k2"}, {cv.p1, "p1"}, {cv.p2, "p2"}, {cv.k3, "k3"}}) {
    require_finite(value, name);
  }
  const double f = focal_length_px, f2 = f * f;
  DistortionCoefficients k;
  k.A1 = cv.k1 / f2;
  k.A2 = cv.k2 / (f2 * f2);
  k.A3 = cv.k3 / (f2 * f2 * f2);
  k.B1 = cv.p2 / f;
  k.B2 = cv.p1 / f;
  if (!std::isfinite(k.A1) || !std::isfinite(k.A2) || !std::isfinite(k.A3) || !std::isfinite(k.B1) || !std::isfinite(k.B2)) {
    throw InvalidArgument(std::string(focal_length_name), "is too small: k1, k2, k3, p1, p2 over its powers (A1 = k1/f², …) overflow");
  }
  return k;
}

std::optional<OpenCvDistortion> opencv_from_distortion(const DistortionCoefficients& k, double focal_length_px) {
  require_coefficients(k);
  require_positive(focal_length_px, "focal_length_px");
  if (k.r0_px != 0.0 || k.C1 != 0.0 || k.C2 != 0.0) return std::nullopt;
  const double f = focal_length_px, f2 = f * f;
  return OpenCvDistortion{k.A1 * f2, k.A2 * f2 * f2, k.B2 * f, k.B1 * f, k.A3 * f2 * f2 * f2};
}

}  // namespace fovx
