#pragma once
// The formulas of §2.2 exactly as the dissertation prints them, kept so that a reviewer can compare
// them with what fovx implements. Nothing in the pipeline calls these; see spec/errata.md.

#include "fovx/geometry/types.hpp"

namespace fovx::printed {

/// Eq. 2.3 as printed: the passive rotation about x (maps original to rotated coordinates). ERR-2.2.
Mat3 rotation_x_eq_2_3(double phi_rad);
/// Eq. 2.3 as printed: the passive rotation about y. ERR-2.2.
Mat3 rotation_y_eq_2_3(double theta_rad);
/// Eq. 2.3 as printed: the passive rotation about z. ERR-2.2.
Mat3 rotation_z_eq_2_3(double psi_rad);
/// Eq. 2.4 as printed: R_z·R_y·R_x of the printed passive matrices (an x-y'-z'' rotation). ERR-2.2.
Mat3 rotation_eq_2_4(const EulerAngles& euler);
/// Eq. 2.1 as printed: p_s = R_bs·p_b + t_bs, with t_bs the position of s in b. ERR-2.1.
Vec3 point_s_eq_2_1(const Mat3& R_bs, const Vec3& t_bs, const Vec3& p_b);
/// Eq. 2.11 as printed: bT_l = (cT_l)⁻¹·(bT_c)⁻¹ with pose matrices; it yields the pose of b in l. ERR-2.5.
Mat4 transform_eq_2_11(const Mat4& T_c_l, const Mat4& T_b_c);
/// Eq. 2.20 as printed: (oT_l)⁻¹ = (oT_b)⁻¹·(bT_l)⁻¹, the factors in reversed order. ERR-2.7.
Mat4 transform_eq_2_20(const Mat4& T_o_b, const Mat4& T_b_l);

}  // namespace fovx::printed
