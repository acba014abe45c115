#pragma once
// spec: EQ-2.1, EQ-2.2, EQ-2.5 … EQ-2.12 (spec/2.2-frames.md)
// Every 4×4 matrix here is named T_a_from_b: it maps homogeneous b-coordinates to a-coordinates and
// is at the same time the pose of frame b expressed in frame a (the printed ^aT_b; ERR-2.4).

#include "fovx/geometry/types.hpp"

namespace fovx {

/// p_s = R_b_from_sᵀ·(p_b − t_b_s): a b-point in s, with t_b_s the origin of s in b (ERR-2.1).
/// spec: EQ-2.1
Vec3 point_s_from_b(const Mat3& R_b_from_s, const Vec3& t_b_s, const Vec3& p_b);
/// p_b = R_b_from_s·p_s + t_b_s: an s-point in b; the exact inverse of EQ-2.1.
/// spec: EQ-2.2
Vec3 point_b_from_s(const Mat3& R_b_from_s, const Vec3& t_b_s, const Vec3& p_s);

/// T_b_from_s = [R_b_from_s t_b_s; 0 0 0 1] (ERR-2.3 for the printed block layout).
/// spec: EQ-2.5
Mat4 homogeneous_transform(const Mat3& R_b_from_s, const Vec3& t_b_s);
/// T_b_from_a = (T_a_from_b)⁻¹ in closed form [Rᵀ −Rᵀt; 0 1].
/// spec: EQ-2.6
Mat4 inverse_transform(const Mat4& T_a_from_b);
/// p_a = T_a_from_b·[p_b; 1] (ERR-2.4 for the printed direction).
/// spec: EQ-2.7
Vec3 transform_point(const Mat4& T_a_from_b, const Vec3& p_b);
/// T_a_from_c = T_a_from_b·T_b_from_c: the chaining that eqs. 2.8, 2.11 and 2.12 instantiate.
/// spec: EQ-2.8, EQ-2.11, EQ-2.12
Mat4 compose(const Mat4& T_a_from_b, const Mat4& T_b_from_c);

/// T_o_from_c = T_o_from_b·T_b_from_c: camera pose in the local world frame.
/// spec: EQ-2.8
Mat4 transform_o_from_c(const Mat4& T_o_from_b, const Mat4& T_b_from_c);
/// T_c_from_o = (T_b_from_c)⁻¹·(T_o_from_b)⁻¹.
/// spec: EQ-2.9
Mat4 transform_c_from_o(const Mat4& T_o_from_b, const Mat4& T_b_from_c);
/// p_o = T_o_from_c·p_c (the printed (oT_c)⁻¹ is ERR-2.4).
/// spec: EQ-2.10
Vec3 point_o_from_c(const Mat4& T_o_from_c, const Vec3& p_c);
/// T_b_from_l = T_b_from_c·T_c_from_l (the printed (cT_l)⁻¹(bT_c)⁻¹ is ERR-2.5).
/// spec: EQ-2.11
Mat4 transform_b_from_l(const Mat4& T_b_from_c, const Mat4& T_c_from_l);
/// p_o = T_o_from_b·T_b_from_l·p_l: a laser point in the local world frame.
/// spec: EQ-2.12
Vec3 point_o_from_l(const Mat4& T_o_from_b, const Mat4& T_b_from_l, const Vec3& p_l);

}  // namespace fovx
