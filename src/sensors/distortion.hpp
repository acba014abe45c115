#pragma once
// spec: EQ-2.32 … EQ-2.38, ALG-distort, ALG-undistort, ALG-opencv-distortion (spec/2.3-sensors.md)
// Lens distortion in pixels about the principal point H. The distortion Δq is a function of the ideal
// (distortion-free) point: observed = ideal + Δq(ideal) (ERR-2.12); undistortion is iterative.

#include <optional>
#include <string_view>

#include "fovx/sensors/camera_model.hpp"

namespace fovx {

/// Coefficients of eqs. 2.36–2.38 for coordinates in pixels (A_i in px^(−2i), B_i in px⁻¹, C_i unitless).
struct DistortionCoefficients {
  double A1 = 0.0, A2 = 0.0, A3 = 0.0;  ///< radial-symmetric
  double r0_px = 0.0;                   ///< radius of zero radial distortion, ≥ 0
  double B1 = 0.0, B2 = 0.0;            ///< decentering (Brown / Luhmann, ERR-2.13)
  double C1 = 0.0, C2 = 0.0;            ///< affinity and shear
};

/// q° = q − H.
/// spec: EQ-2.32
Vec2 centred_image_point(const Vec2& q_px, const Vec2& principal_point_px);

/// r° = √(x°² + y°²).
/// spec: EQ-2.33
double image_radius_px(const Vec2& q_centred_px);

/// Eq. 2.34: the observed centred point q° = q' + Δq of the ideal centred point q' and its distortion.
/// spec: EQ-2.34
Vec2 observed_centred_point(const Vec2& q_ideal_centred_px, const Vec2& distortion_px);

/// Δq_sym = q·(A1(r²−r0²) + A2(r⁴−r0⁴) + A3(r⁶−r0⁶)), i.e. q·Δr_sym/r.
/// spec: EQ-2.36
Vec2 radial_distortion_px(const DistortionCoefficients& k, const Vec2& q_centred_px);

/// Δx = B1(r² + 2x²) + 2B2·xy, Δy = B2(r² + 2y²) + 2B1·xy (Brown 1971, Luhmann; not the print, ERR-2.13).
/// spec: EQ-2.37
Vec2 decentering_distortion_px(const DistortionCoefficients& k, const Vec2& q_centred_px);

/// Δx = C1·x + C2·y, Δy = 0.
/// spec: EQ-2.38
Vec2 affine_distortion_px(const DistortionCoefficients& k, const Vec2& q_centred_px);

/// Δq = Δq_sym + Δq_asym + Δq_aff at the ideal centred point.
/// spec: EQ-2.35
Vec2 distortion_px(const DistortionCoefficients& k, const Vec2& q_ideal_centred_px);

/// Ideal → observed pixel: H + q' + Δq(q') with q' = q_ideal − H.
/// spec: ALG-distort
Vec2 distort(const DistortionCoefficients& k, const Vec2& principal_point_px, const Vec2& q_ideal_px);

/// Stopping rule of undistort.
struct UndistortCriterion {
  double step_tolerance_px = 1e-10;  ///< stop when an iteration moves the estimate less than this
  int max_iterations = 100;
};

/// Observed → ideal pixel by the fixed-point iteration q'_{k+1} = q° − Δq(q'_k), q'_0 = q°. An
/// InvalidArgument naming q_observed_px reports non-convergence within the criterion.
/// spec: ALG-undistort
Vec2 undistort(const DistortionCoefficients& k, const Vec2& principal_point_px, const Vec2& q_observed_px,
               const UndistortCriterion& criterion = {});

/// OpenCV's (k1, k2, p1, p2, k3) on normalised coordinates.
struct OpenCvDistortion {
  double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0, k3 = 0.0;
};

/// Our coefficients for a camera with square pixels, no shear and focal length f (px):
/// A1 = k1/f², A2 = k2/f⁴, A3 = k3/f⁶, B1 = p2/f, B2 = p1/f, r0 = C1 = C2 = 0. A focal length so small
/// that a coefficient overflows is rejected under focal_length_name (a camera's "fx_px").
/// spec: ALG-opencv-distortion
DistortionCoefficients distortion_from_opencv(const OpenCvDistortion& cv, double focal_length_px,
                                              std::string_view focal_length_name = "focal_length_px");

/// The inverse of distortion_from_opencv; nullopt when r0, C1 or C2 is not zero (not representable).
/// spec: ALG-opencv-distortion
std::optional<OpenCvDistortion> opencv_from_distortion(const DistortionCoefficients& k, double focal_length_px);

}  // namespace fovx
