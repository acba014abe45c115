#pragma once
// spec: ALG-calibration-uncertainty (spec/3.1-calibration.md) — how well the views determine the six
// parameters of c←l: the covariance of a least-squares solution from the Jacobian at the solution.

#include <Eigen/Core>
#include <vector>

#include "fovx/calibration/extrinsic_solver.hpp"

namespace fovx {

/// Σ = s²·(JᵀJ)⁻¹ with s² = Σ r² / (m − n), for m residuals r and the m × n Jacobian J at a least-squares
/// solution (Gauss–Markov: independent residuals of equal variance). Needs m > n, finite entries and
/// J of full column rank (InvalidArgument naming J or residuals).
/// spec: ALG-calibration-uncertainty
Eigen::MatrixXd least_squares_covariance(const Eigen::MatrixXd& J, const Eigen::VectorXd& residuals);

/// The spread of the calibration's parameters x = (ω, t) (ALG-calibration-solver) at T_c_from_l.
struct CalibrationUncertainty {
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  Vec3 sigma_rotation_vector_rad = Vec3::Zero();  ///< of ω_x, ω_y, ω_z
  Vec3 sigma_translation_m = Vec3::Zero();        ///< of t_x, t_y, t_z
};

/// least_squares_covariance of calibration_residuals at T_c_from_l, J by central differences in x
/// (step 1e-6 rad and m). At least 6 views, as the solver (InvalidArgument naming views).
/// spec: ALG-calibration-uncertainty
CalibrationUncertainty calibration_uncertainty(const std::vector<CalibrationView>& views, const Mat3& K, const Mat4& T_c_from_l);

}  // namespace fovx
