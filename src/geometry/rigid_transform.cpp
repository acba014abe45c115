#include "fovx/geometry/rigid_transform.hpp"

#include "fovx/core/require.hpp"

namespace fovx {
namespace {

// The arithmetic without the checks: each public function checks its inputs once, under its own
// argument names, and then uses these.
Vec3 applied(const Mat4& T, const Vec3& p) { return T.topLeftCorner<3, 3>() * p + T.topRightCorner<3, 1>(); }

Mat4 inverted(const Mat4& T) {
  const Mat3 R_transposed = T.topLeftCorner<3, 3>().transpose();
  Mat4 inverse = Mat4::Identity();
  inverse.topLeftCorner<3, 3>() = R_transposed;
  inverse.topRightCorner<3, 1>() = -R_transposed * T.topRightCorner<3, 1>();
  return inverse;
}

}  // namespace

Vec3 point_s_from_b(const Mat3& R_b_from_s, const Vec3& t_b_s, const Vec3& p_b) {
  require_rotation(R_b_from_s, "R_b_from_s");
  require_finite(t_b_s, "t_b_s");
  require_finite(p_b, "p_b");
  return R_b_from_s.transpose() * (p_b - t_b_s);
}

Vec3 point_b_from_s(const Mat3& R_b_from_s, const Vec3& t_b_s, const Vec3& p_s) {
  require_rotation(R_b_from_s, "R_b_from_s");
  require_finite(t_b_s, "t_b_s");
  require_finite(p_s, "p_s");
  return R_b_from_s * p_s + t_b_s;
}

Mat4 homogeneous_transform(const Mat3& R_b_from_s, const Vec3& t_b_s) {
  require_rotation(R_b_from_s, "R_b_from_s");
  require_finite(t_b_s, "t_b_s");
  Mat4 T = Mat4::Identity();
  T.topLeftCorner<3, 3>() = R_b_from_s;
  T.topRightCorner<3, 1>() = t_b_s;
  return T;
}

Mat4 inverse_transform(const Mat4& T_a_from_b) {
  require_rigid_transform(T_a_from_b, "T_a_from_b");
  return inverted(T_a_from_b);
}

Vec3 transform_point(const Mat4& T_a_from_b, const Vec3& p_b) {
  require_rigid_transform(T_a_from_b, "T_a_from_b");
  require_finite(p_b, "p_b");
  return applied(T_a_from_b, p_b);
}

Mat4 compose(const Mat4& T_a_from_b, const Mat4& T_b_from_c) {
  require_rigid_transform(T_a_from_b, "T_a_from_b");
  require_rigid_transform(T_b_from_c, "T_b_from_c");
  return T_a_from_b * T_b_from_c;
}

Mat4 transform_o_from_c(const Mat4& T_o_from_b, const Mat4& T_b_from_c) {
  require_rigid_transform(T_o_from_b, "T_o_from_b");
  require_rigid_transform(T_b_from_c, "T_b_from_c");
  return T_o_from_b * T_b_from_c;
}

Mat4 transform_c_from_o(const Mat4& T_o_from_b, const Mat4& T_b_from_c) {
  require_rigid_transform(T_o_from_b, "T_o_from_b");
  require_rigid_transform(T_b_from_c, "T_b_from_c");
  return inverted(T_b_from_c) * inverted(T_o_from_b);
}

Vec3 point_o_from_c(const Mat4& T_o_from_c, const Vec3& p_c) {
  require_rigid_transform(T_o_from_c, "T_o_from_c");
  require_finite(p_c, "p_c");
  return applied(T_o_from_c, p_c);
}

Mat4 transform_b_from_l(const Mat4& T_b_from_c, const Mat4& T_c_from_l) {
  require_rigid_transform(T_b_from_c, "T_b_from_c");
  require_rigid_transform(T_c_from_l, "T_c_from_l");
  return T_b_from_c * T_c_from_l;
}

Vec3 point_o_from_l(const Mat4& T_o_from_b, const Mat4& T_b_from_l, const Vec3& p_l) {
  require_rigid_transform(T_o_from_b, "T_o_from_b");
  require_rigid_transform(T_b_from_l, "T_b_from_l");
  require_finite(p_l, "p_l");
  return applied(T_o_from_b * T_b_from_l, p_l);
}

}  // namespace fovx
