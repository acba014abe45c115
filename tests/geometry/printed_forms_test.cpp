// Pins of the §2.2 errata: the printed forms next to what fovx implements.
// spec: ERR-2.1, ERR-2.2, ERR-2.5, ERR-2.7
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "fovx/geometry/motion_compensation.hpp"
#include "fovx/geometry/printed_forms.hpp"
#include "support/geometry_generators.hpp"

using namespace fovx;
using fovx::test::kPi;
using fovx::test::max_abs_difference;

TEST_CASE("printed eq. 2.1 does not send the origin of s to zero, the corrected form does", "[ERR-2.1][analytic]") {
  const Mat3 R = rotation_z(kPi / 2);
  const Vec3 t_b_s(1, 2, 3);
  CHECK(max_abs_difference(point_s_from_b(R, t_b_s, t_b_s), Vec3::Zero()) == 0.0);
  // Printed: R·t + t = (−2, 1, 3) + (1, 2, 3), worked by hand.
  CHECK(max_abs_difference(printed::point_s_eq_2_1(R, t_b_s, t_b_s), Vec3(-1, 3, 6)) < 1e-15);
}

TEST_CASE("printed eq. 2.3 matrices are the transposes (passive forms) of ours", "[ERR-2.2][EQ-2.3][property]") {
  rc::prop("R_n,printed(a) = R_n(a)^T", [] {
    const double a = *fovx::test::uniform(-kPi, kPi);
    RC_ASSERT(max_abs_difference(printed::rotation_x_eq_2_3(a), rotation_x(a).transpose()) < 1e-16);
    RC_ASSERT(max_abs_difference(printed::rotation_y_eq_2_3(a), rotation_y(a).transpose()) < 1e-16);
    RC_ASSERT(max_abs_difference(printed::rotation_z_eq_2_3(a), rotation_z(a).transpose()) < 1e-16);
  });
}

TEST_CASE("with passive matrices the z-y'-x'' DCM is R_x·R_y·R_z, not the printed R_z·R_y·R_x", "[ERR-2.2][EQ-2.4][property]") {
  rc::prop("R_b_from_s = (Rx_p Ry_p Rz_p)^T, while printed 2.4 = (Rx Ry Rz)^T", [] {
    const EulerAngles e = *fovx::test::any_euler();
    const Mat3 dcm_s_from_b =
        printed::rotation_x_eq_2_3(e.phi_rad) * printed::rotation_y_eq_2_3(e.theta_rad) * printed::rotation_z_eq_2_3(e.psi_rad);
    RC_ASSERT(max_abs_difference(rotation_b_from_s(e), dcm_s_from_b.transpose()) < 1e-14);
    const Mat3 x_y_z = rotation_x(e.phi_rad) * rotation_y(e.theta_rad) * rotation_z(e.psi_rad);
    RC_ASSERT(max_abs_difference(printed::rotation_eq_2_4(e), x_y_z.transpose()) < 1e-14);
  });
}

TEST_CASE("printed eq. 2.4 differs from the z-y'-x'' rotation for a generic attitude", "[ERR-2.2][analytic]") {
  const EulerAngles e{0.3, 0.2, 0.1};
  const Mat3 ours = rotation_b_from_s(e);
  CHECK(max_abs_difference(printed::rotation_eq_2_4(e), ours) > 0.1);
  CHECK(max_abs_difference(printed::rotation_eq_2_4(e), ours.transpose()) > 1e-3);
  // For a single axis the two only differ by transposition.
  CHECK(max_abs_difference(printed::rotation_eq_2_4({0, 0, 0.7}), rotation_b_from_s({0, 0, 0.7}).transpose()) < 1e-16);
}

TEST_CASE("printed eq. 2.11 yields the inverse of the laser pose on the carrier", "[ERR-2.5][property]") {
  rc::prop("(cT_l)^-1 (bT_c)^-1 = (T_b_from_c T_c_from_l)^-1", [] {
    const Mat4 T_b_from_c = *fovx::test::any_rigid_transform();
    const Mat4 T_c_from_l = *fovx::test::any_rigid_transform();
    const Mat4 ours = transform_b_from_l(T_b_from_c, T_c_from_l);
    RC_ASSERT(max_abs_difference(printed::transform_eq_2_11(T_c_from_l, T_b_from_c), inverse_transform(ours)) < 1e-9);
  });
}

TEST_CASE("printed eq. 2.20 multiplies the inverses in the wrong order", "[ERR-2.7][analytic]") {
  const Mat4 T_o_from_b = homogeneous_transform(rotation_z(kPi / 2), Vec3(10, 0, 0));
  const Mat4 T_b_from_l = homogeneous_transform(Mat3::Identity(), Vec3(1, 0, 0));
  const Mat4 T_l_from_o = inverse_transform(compose(T_o_from_b, T_b_from_l));
  // The laser sits at o-position (10, 1, 0) looking east; the o-origin seen from it, worked by hand:
  // p_l = R_z(90°)ᵀ·(0 − (10, 1, 0)) = (−1, 10, 0).
  CHECK(max_abs_difference(transform_point(T_l_from_o, Vec3::Zero()), Vec3(-1, 10, 0)) < 1e-14);
  CHECK(max_abs_difference(printed::transform_eq_2_20(T_o_from_b, T_b_from_l), T_l_from_o) > 0.5);
}
