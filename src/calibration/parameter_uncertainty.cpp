#include "fovx/calibration/parameter_uncertainty.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <string>

#include "fovx/core/error_context.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {

Eigen::MatrixXd least_squares_covariance(const Eigen::MatrixXd& J, const Eigen::VectorXd& residuals) {
  require_finite(J, "J");
  require_finite(residuals, "residuals");
  const Eigen::Index m = J.rows(), n = J.cols();
  if (residuals.size() != m) throw InvalidArgument("residuals", "needs one entry per row of J");
  if (m <= n) throw InvalidArgument("J", "needs more rows (residuals) than columns (parameters) to estimate s²");
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(J);
  if (qr.rank() < n) {
    throw InvalidArgument(
        "J", "has rank " + std::to_string(qr.rank()) + " < " + std::to_string(n) + ": the residuals do not determine every parameter");
  }
  const double s2 = residuals.squaredNorm() / static_cast<double>(m - n);
  const Eigen::MatrixXd normal = J.transpose() * J;
  return s2 * normal.ldlt().solve(Eigen::MatrixXd::Identity(n, n));
}

CalibrationUncertainty calibration_uncertainty(const std::vector<CalibrationView>& views, const Mat3& K, const Mat4& T_c_from_l) {
  require_enough_calibration_views(views);
  const Eigen::Matrix<double, 6, 1> x = rotation_vector_from_transform(T_c_from_l);
  const Eigen::VectorXd r = calibration_residuals(views, K, T_c_from_l);
  constexpr double kStep = 1e-6;
  Eigen::MatrixXd J(r.size(), 6);
  for (int k = 0; k < 6; ++k) {
    Eigen::Matrix<double, 6, 1> step = Eigen::Matrix<double, 6, 1>::Zero();
    step(k) = kStep;
    J.col(k) = (calibration_residuals(views, K, transform_from_rotation_vector(x + step)) -
                calibration_residuals(views, K, transform_from_rotation_vector(x - step))) /
               (2 * kStep);
  }
  require_finite_result(J, "J", "K, T_c_from_l and the views' corners a, b, c and points E, F");
  CalibrationUncertainty u;
  u.covariance = with_inputs_named({"J"}, "J", "J: the residuals' Jacobian at K, T_c_from_l and the views' corners and points",
                                   [&] { return Eigen::Matrix<double, 6, 6>(least_squares_covariance(J, r)); });
  const Eigen::Matrix<double, 6, 1> sigma = u.covariance.diagonal().cwiseSqrt();
  u.sigma_rotation_vector_rad = sigma.head<3>();
  u.sigma_translation_m = sigma.tail<3>();
  return u;
}

}  // namespace fovx
