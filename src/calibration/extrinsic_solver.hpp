#pragma once
// spec: EQ-3.2, ALG-calibration-solver (spec/3.1-calibration.md) — Li et al.'s line-feature calibration:
// the laser's points E and F, projected with the sought T_c_from_l, must lie on the image lines ab and
// ac of the target's corners.

#include <Eigen/Core>
#include <string_view>
#include <vector>

#include "fovx/calibration/line_features.hpp"

namespace fovx {

/// The features of one view: the target's corners in the ideal (undistorted) image — a the apex, b and
/// c the base corners — and the laser's points E (on the leg AB) and F (on the leg AC) in l.
struct CalibrationView {
  Vec2 a_px = Vec2::Zero(), b_px = Vec2::Zero(), c_px = Vec2::Zero();
  Vec3 E_l_m = Vec3::Zero(), F_l_m = Vec3::Zero();
};

/// Rejects a view whose corners or laser points are not finite, naming argument and the member
/// ("views[3].c_px"): the distance of EQ-3.1 would name its own parameters, a corner c as its b.
void require_finite_view(const CalibrationView& view, std::string_view argument);

/// The printed cost ε = Σ_i [d(a_i b_i, e_i) + d(a_i c_i, f_i)]² with unsigned distances (ERR-3.4), for
/// e, f the projections K·(T_c_from_l·E) (a point on or behind the camera plane is rejected, naming
/// T_c_from_l).
/// spec: EQ-3.2
double calibration_cost_printed(const std::vector<CalibrationView>& views, const Mat3& K, const Mat4& T_c_from_l);

/// The residuals the solver minimises: per view the signed distances of e from ab and of f from ac
/// (EQ-3.1), so ε_ours = Σ r² = Σ_i [d_e² + d_f²] (ERR-3.4).
/// spec: EQ-3.2
Eigen::VectorXd calibration_residuals(const std::vector<CalibrationView>& views, const Mat3& K, const Mat4& T_c_from_l);

/// T_c_from_l of the parameters x = (ω, t): R = exp([ω]×) (rotation vector, rad), translation t (m).
Mat4 transform_from_rotation_vector(const Eigen::Matrix<double, 6, 1>& x);
/// The inverse of transform_from_rotation_vector (|ω| ≤ π).
Eigen::Matrix<double, 6, 1> rotation_vector_from_transform(const Mat4& T_c_from_l);

/// Six unknowns need at least six views (two residuals each, §3.1.2).
inline constexpr int kMinCalibrationViews = 6;

/// Rejects fewer than kMinCalibrationViews views, naming views.
void require_enough_calibration_views(const std::vector<CalibrationView>& views);

struct CalibrationResult {
  Mat4 T_c_from_l = Mat4::Identity();
  double cost = 0.0;  ///< Σ r² at the solution, px²
  double rms_residual_px = 0.0;
  Eigen::VectorXd residuals_px;  ///< 2 per view: e against ab, f against ac
  int iterations = 0;
  bool converged = false;             ///< the optimiser stopped on a tolerance, not on its budget
  bool likely_local_minimum = false;  ///< rms above max_rms_px: a wrong basin, a bad view or a wrong pairing
};

struct CalibrationSolverOptions {
  double max_rms_px = 2.0;  ///< above this the result is flagged as a likely local minimum
  int max_function_evaluations = 4000;
};

/// Levenberg–Marquardt (Eigen's, numerical Jacobian) over x = (ω, t) from the initial T_c_from_l (the
/// thesis starts at the identity). At least 6 views (InvalidArgument naming views).
/// spec: ALG-calibration-solver
CalibrationResult solve_extrinsics(const std::vector<CalibrationView>& views, const Mat3& K, const Mat4& initial,
                                   const CalibrationSolverOptions& options = {});

}  // namespace fovx
