#include "fovx/geometry/printed_forms.hpp"

#include <cmath>

#include "fovx/core/require.hpp"
#include "fovx/geometry/rigid_transform.hpp"

namespace fovx::printed {

// Entries copied from the printed matrices, not derived from rotation_x/y/z, so that tests comparing
// the two conventions compare two independent writings.
Mat3 rotation_x_eq_2_3(double phi_rad) {
  require_finite(phi_rad, "phi_rad");
  const double c = std::cos(phi_rad), s = std::sin(phi_rad);
  Mat3 R;
  R << 1, 0, 0, 0, c, s, 0, -s, c;
  return R;
}

Mat3 rotation_y_eq_2_3(double theta_rad) {
  require_finite(theta_rad, "theta_rad");
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  Mat3 R;
  R << c, 0, -s, 0, 1, 0, s, 0, c;
  return R;
}

Mat3 rotation_z_eq_2_3(double psi_rad) {
  require_finite(psi_rad, "psi_rad");
  const double c = std::cos(psi_rad), s = std::sin(psi_rad);
  Mat3 R;
  R << c, s, 0, -s, c, 0, 0, 0, 1;
  return R;
}

Mat3 rotation_eq_2_4(const EulerAngles& euler) {
  return rotation_z_eq_2_3(euler.psi_rad) * rotation_y_eq_2_3(euler.theta_rad) * rotation_x_eq_2_3(euler.phi_rad);
}

Vec3 point_s_eq_2_1(const Mat3& R_bs, const Vec3& t_bs, const Vec3& p_b) { return R_bs * p_b + t_bs; }

Mat4 transform_eq_2_11(const Mat4& T_c_l, const Mat4& T_b_c) { return inverse_transform(T_c_l) * inverse_transform(T_b_c); }

Mat4 transform_eq_2_20(const Mat4& T_o_b, const Mat4& T_b_l) { return inverse_transform(T_o_b) * inverse_transform(T_b_l); }

}  // namespace fovx::printed
