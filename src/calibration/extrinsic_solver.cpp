#include "fovx/calibration/extrinsic_solver.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/geometry/rigid_transform.hpp"

namespace fovx {
namespace {

Vec2 projected_px(const Mat3& K, const Mat4& T_c_from_l, const Vec3& p_l, bool& behind) {
  const Vec3 p_c = T_c_from_l.topLeftCorner<3, 3>() * p_l + T_c_from_l.topRightCorner<3, 1>();
  behind = behind || !(p_c.z() > 1e-9);
  const Vec3 q = K * p_c;
  return q.head<2>() / std::max(q.z(), 1e-9);
}

struct Distances {
  double e_from_ab, f_from_ac;
};

Distances view_distances(const CalibrationView& v, const Mat3& K, const Mat4& T, bool& behind) {
  const Vec2 e = projected_px(K, T, v.E_l_m, behind), f = projected_px(K, T, v.F_l_m, behind);
  require_finite_result(e, "views", "K, T_c_from_l and a view's E_l_m");
  require_finite_result(f, "views", "K, T_c_from_l and a view's F_l_m");
  return {signed_point_line_distance_px(v.a_px, v.b_px, e), signed_point_line_distance_px(v.a_px, v.c_px, f)};
}

// Eigen's LM functor: 6 parameters, 2 residuals per view.
struct Residuals {
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  const std::vector<CalibrationView>* views;
  const Mat3* K;
  int inputs() const { return 6; }
  int values() const { return 2 * static_cast<int>(views->size()); }
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& r) const {
    const Mat4 T = transform_from_rotation_vector(x);
    bool behind = false;
    for (std::size_t i = 0; i < views->size(); ++i) {
      const Distances d = view_distances((*views)[i], *K, T, behind);
      r(2 * static_cast<Eigen::Index>(i)) = d.e_from_ab;
      r(2 * static_cast<Eigen::Index>(i) + 1) = d.f_from_ac;
    }
    return 0;
  }
};

// Every view by its index (views[i]); the calibration's few views need no lazier naming.
void require_views(const std::vector<CalibrationView>& views, const Mat3& K) {
  require_finite(K, "K");
  for (std::size_t i = 0; i < views.size(); ++i) require_finite_view(views[i], indexed_name("views", i));
}

}  // namespace

void require_finite_view(const CalibrationView& view, std::string_view argument) {
  require_finite(view.a_px, argument, ".a_px");
  require_finite(view.b_px, argument, ".b_px");
  require_finite(view.c_px, argument, ".c_px");
  require_finite(view.E_l_m, argument, ".E_l_m");
  require_finite(view.F_l_m, argument, ".F_l_m");
}

Mat4 transform_from_rotation_vector(const Eigen::Matrix<double, 6, 1>& x) {
  const Vec3 omega = x.head<3>();
  const double angle = omega.norm();
  const Mat3 R = angle > 0.0 ? Mat3(Eigen::AngleAxisd(angle, omega / angle)) : Mat3::Identity();
  return homogeneous_transform(R, x.tail<3>());
}

Eigen::Matrix<double, 6, 1> rotation_vector_from_transform(const Mat4& T) {
  require_rigid_transform(T, "T_c_from_l");
  const Eigen::AngleAxisd aa(Mat3(T.topLeftCorner<3, 3>()));
  Eigen::Matrix<double, 6, 1> x;
  x.head<3>() = aa.angle() * aa.axis();
  x.tail<3>() = T.topRightCorner<3, 1>();
  return x;
}

void require_enough_calibration_views(const std::vector<CalibrationView>& views) {
  if (static_cast<int>(views.size()) < kMinCalibrationViews) {
    throw InvalidArgument(
        "views", "needs at least " + std::to_string(kMinCalibrationViews) + " views for six unknowns, got " + std::to_string(views.size()));
  }
}

double calibration_cost_printed(const std::vector<CalibrationView>& views, const Mat3& K, const Mat4& T_c_from_l) {
  require_views(views, K);
  require_rigid_transform(T_c_from_l, "T_c_from_l");
  double cost = 0.0;
  bool behind = false;
  for (const auto& v : views) {
    const Distances d = view_distances(v, K, T_c_from_l, behind);
    cost += std::pow(std::abs(d.e_from_ab) + std::abs(d.f_from_ac), 2);
  }
  if (behind) throw InvalidArgument("T_c_from_l", "puts a laser point on or behind the camera plane");
  return cost;
}

Eigen::VectorXd calibration_residuals(const std::vector<CalibrationView>& views, const Mat3& K, const Mat4& T_c_from_l) {
  require_views(views, K);
  require_rigid_transform(T_c_from_l, "T_c_from_l");
  Eigen::VectorXd r(2 * static_cast<Eigen::Index>(views.size()));
  bool behind = false;
  for (std::size_t i = 0; i < views.size(); ++i) {
    const Distances d = view_distances(views[i], K, T_c_from_l, behind);
    r(2 * static_cast<Eigen::Index>(i)) = d.e_from_ab;
    r(2 * static_cast<Eigen::Index>(i) + 1) = d.f_from_ac;
  }
  if (behind) throw InvalidArgument("T_c_from_l", "puts a laser point on or behind the camera plane");
  return r;
}

CalibrationResult solve_extrinsics(const std::vector<CalibrationView>& views, const Mat3& K, const Mat4& initial,
                                   const CalibrationSolverOptions& options) {
  require_enough_calibration_views(views);
  require_views(views, K);
  require_rigid_transform(initial, "initial");
  Residuals functor{&views, &K};
  Eigen::NumericalDiff<Residuals> numerical(functor);
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<Residuals>> lm(numerical);
  lm.parameters.maxfev = options.max_function_evaluations;
  lm.parameters.xtol = 1e-12;
  lm.parameters.ftol = 1e-14;
  Eigen::VectorXd x = rotation_vector_from_transform(initial);
  const auto status = lm.minimize(x);
  CalibrationResult result;
  result.T_c_from_l = transform_from_rotation_vector(x);
  result.residuals_px = Eigen::VectorXd(2 * static_cast<Eigen::Index>(views.size()));
  functor(x, result.residuals_px);
  result.cost = result.residuals_px.squaredNorm();
  result.rms_residual_px = std::sqrt(result.cost / static_cast<double>(result.residuals_px.size()));
  result.iterations = static_cast<int>(lm.iter);
  result.converged = status == Eigen::LevenbergMarquardtSpace::RelativeReductionTooSmall ||
                     status == Eigen::LevenbergMarquardtSpace::RelativeErrorTooSmall ||
                     status == Eigen::LevenbergMarquardtSpace::RelativeErrorAndReductionTooSmall ||
                     status == Eigen::LevenbergMarquardtSpace::CosinusTooSmall || status == Eigen::LevenbergMarquardtSpace::XtolTooSmall ||
                     status == Eigen::LevenbergMarquardtSpace::FtolTooSmall;
  bool behind = false;
  for (const auto& v : views) view_distances(v, K, result.T_c_from_l, behind);
  result.likely_local_minimum = behind || result.rms_residual_px > options.max_rms_px;
  return result;
}

}  // namespace fovx
