#include "geometry/rigid_transform.hpp"

#include "core/require.hpp"

namespace fovx {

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
  const Mat3 R_b_from_a = T_a_from_b.topLeftCorner<3, 3>().transpose();
  Mat4 T_b_from_a = Mat4::Identity();
  T_b_from_a.topLeftCorner<3, 3>() = R_b_from_a;
  T_b_from_a.topRightCorner<3, 1>() = -R_b_from_a * T_a_from_b.topRightCorner<3, 1>();
  return T_b_from_a;
}

Vec3 transform_point(const Mat4& T_a_from_b, const Vec3& p_b) {
  require_rigid_transform(T_a_from_b, "T_a_from_b");
  require_finite(p_b, "p_b");
  return T_a_from_b.topLeftCorner<3, 3>() * p_b + T_a_from_b.topRightCorner<3, 1>();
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
  return inverse_transform(T_b_from_c) * inverse_transform(T_o_from_b);
}

Vec3 point_o_from_c(const Mat4& T_o_from_c, const Vec3& p_c) {
  require_rigid_transform(T_o_from_c, "T_o_from_c");
  require_finite(p_c, "p_c");
  return transform_point(T_o_from_c, p_c);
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
  return transform_point(T_o_from_b * T_b_from_l, p_l);
}

}  // namespace fovx
