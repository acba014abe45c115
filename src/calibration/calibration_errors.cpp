#include "calibration/calibration_errors.hpp"

#include <cmath>

#include "core/require.hpp"
#include "geometry/rotation.hpp"

namespace fovx {
namespace {

constexpr double kPi = 3.14159265358979323846;

double wrapped_abs_rad(double difference_rad) {
  return std::abs(std::remainder(difference_rad, 2.0 * kPi));
}

}  // namespace

CalibrationErrors calibration_errors(const Mat4& estimate, const Mat4& truth) {
  require_rigid_transform(estimate, "estimate");
  require_rigid_transform(truth, "truth");
  const Vec3 dt = (estimate.topRightCorner<3, 1>() - truth.topRightCorner<3, 1>()).cwiseAbs();
  const EulerAngles e = euler_from_rotation(estimate.topLeftCorner<3, 3>()).euler;
  const EulerAngles g = euler_from_rotation(truth.topLeftCorner<3, 3>()).euler;
  const double sum_rad = wrapped_abs_rad(e.phi_rad - g.phi_rad) + wrapped_abs_rad(e.theta_rad - g.theta_rad) +
                         wrapped_abs_rad(e.psi_rad - g.psi_rad);
  return CalibrationErrors{dt.sum() / 3.0, sum_rad / 3.0 * 180.0 / kPi};
}

}  // namespace fovx
