#include "fovx/calibration/calibration_errors.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "fovx/core/require.hpp"
#include "fovx/geometry/rotation.hpp"

namespace fovx {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

double wrapped_abs_rad(double difference_rad) { return std::abs(std::remainder(difference_rad, 2.0 * std::numbers::pi)); }

}  // namespace

CalibrationErrors calibration_errors(const Mat4& estimate, const Mat4& truth) {
  require_rigid_transform(estimate, "estimate");
  require_rigid_transform(truth, "truth");
  const Vec3 dt = (estimate.topRightCorner<3, 1>() - truth.topRightCorner<3, 1>()).cwiseAbs();
  const Mat3 R_difference = estimate.topLeftCorner<3, 3>().transpose() * truth.topLeftCorner<3, 3>();
  const EulerAngles e = euler_from_rotation(estimate.topLeftCorner<3, 3>()).euler;
  const EulerAngles g = euler_from_rotation(truth.topLeftCorner<3, 3>()).euler;
  const double sum_rad =
      wrapped_abs_rad(e.phi_rad - g.phi_rad) + wrapped_abs_rad(e.theta_rad - g.theta_rad) + wrapped_abs_rad(e.psi_rad - g.psi_rad);
  return CalibrationErrors{dt.sum() / 3.0, sum_rad / 3.0 * kDegPerRad, dt.norm(), Eigen::AngleAxisd(R_difference).angle() * kDegPerRad};
}

}  // namespace fovx
