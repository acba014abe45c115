// spec: EQ-2.1, EQ-2.2, EQ-2.5 … EQ-2.12, ERR-2.3, ERR-2.4
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "fovx/core/invalid_argument.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;
using fovx::test::kPi;
using fovx::test::max_abs_difference;
using fovx::test::rejected_argument;

namespace {

// A hand-worked chain: carrier at (10, 20, −5) in o, yawed 90° (nose east); camera 1 m ahead and
// 0.5 m below the centre of mass, looking forward (c_z = b_x, c_x = b_y, c_y = b_z); laser 0.1 m
// below the camera (along c_y), parallel to it.
struct HandChain {
  Mat4 T_o_from_b = homogeneous_transform(rotation_z(kPi / 2), Vec3(10, 20, -5));
  Mat4 T_b_from_c = homogeneous_transform((Mat3() << 0, 0, 1, 1, 0, 0, 0, 1, 0).finished(), Vec3(1, 0, 0.5));
  Mat4 T_c_from_l = homogeneous_transform(Mat3::Identity(), Vec3(0, 0.1, 0));
};

}  // namespace

TEST_CASE("EQ-2.1/2.2 on a hand-worked sensor mount", "[EQ-2.1][EQ-2.2][analytic]") {
  const Mat3 R_b_from_s = rotation_z(kPi / 2);  // sensor x along body y
  const Vec3 t_b_s(1, 2, 3);
  // A point 2 m along the sensor's x axis is at body (1, 4, 3).
  CHECK(max_abs_difference(point_b_from_s(R_b_from_s, t_b_s, Vec3(2, 0, 0)), Vec3(1, 4, 3)) < 1e-15);
  CHECK(max_abs_difference(point_s_from_b(R_b_from_s, t_b_s, Vec3(1, 4, 3)), Vec3(2, 0, 0)) < 1e-15);
}

TEST_CASE("EQ-2.1 and EQ-2.2 are inverse to each other", "[EQ-2.1][EQ-2.2][property]") {
  rc::prop("p_s -> p_b -> p_s and p_b -> p_s -> p_b are identities; distances are kept", [] {
    const Mat3 R = *fovx::test::any_rotation();
    const Vec3 t = *fovx::test::vec3_in(-50, 50), p = *fovx::test::vec3_in(-50, 50), q = *fovx::test::vec3_in(-50, 50);
    RC_ASSERT(max_abs_difference(point_s_from_b(R, t, point_b_from_s(R, t, p)), p) < 1e-12);
    RC_ASSERT(max_abs_difference(point_b_from_s(R, t, point_s_from_b(R, t, p)), p) < 1e-12);
    RC_ASSERT(std::abs((point_s_from_b(R, t, p) - point_s_from_b(R, t, q)).norm() - (p - q).norm()) < 1e-11);
  });
}

TEST_CASE("the homogeneous matrix puts R top-left and t in the last column", "[EQ-2.5][ERR-2.3][analytic]") {
  const Mat4 T = homogeneous_transform(rotation_x(kPi / 2), Vec3(4, 5, 6));
  Mat4 expected;
  expected << 1, 0, 0, 4, 0, 0, -1, 5, 0, 1, 0, 6, 0, 0, 0, 1;
  CHECK(max_abs_difference(T, expected) < 1e-15);
  CHECK(rejected_argument([] { homogeneous_transform(2 * Mat3::Identity(), Vec3::Zero()); }) == "R_b_from_s");
  CHECK(rejected_argument([] { homogeneous_transform(Mat3::Identity(), Vec3(0, NAN, 0)); }) == "t_b_s");
}

TEST_CASE("the homogeneous matrix acts on points like EQ-2.2", "[EQ-2.5][EQ-2.7][property]") {
  rc::prop("T_b_from_s·[p;1] = R p + t", [] {
    const Mat3 R = *fovx::test::any_rotation();
    const Vec3 t = *fovx::test::vec3_in(-50, 50), p = *fovx::test::vec3_in(-50, 50);
    const Mat4 T = homogeneous_transform(R, t);
    RC_ASSERT(max_abs_difference(transform_point(T, p), point_b_from_s(R, t, p)) < 1e-12);
    RC_ASSERT(T.row(3) == Eigen::RowVector4d(0, 0, 0, 1));
  });
}

TEST_CASE("inverse of a hand-written transform", "[EQ-2.6][analytic]") {
  const Mat4 T_a_from_b = homogeneous_transform(rotation_z(kPi / 2), Vec3(1, 0, 0));
  Mat4 expected;  // Rᵀ = R_z(−90°), −Rᵀt = −(0, −1, 0)
  expected << 0, 1, 0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 1;
  CHECK(max_abs_difference(inverse_transform(T_a_from_b), expected) < 1e-15);
  Mat4 sheared = Mat4::Identity();
  sheared(0, 1) = 0.1;
  CHECK(rejected_argument([&] { inverse_transform(sheared); }) == "T_a_from_b");
  Mat4 projective = Mat4::Identity();
  projective(3, 0) = 1e-3;
  CHECK(rejected_argument([&] { inverse_transform(projective); }) == "T_a_from_b");
}

TEST_CASE("inverse composed with the transform is the identity", "[EQ-2.6][property]") {
  rc::prop("T^-1 T = T T^-1 = I and the closed form equals the general inverse", [] {
    const Mat4 T = *fovx::test::any_rigid_transform();
    RC_ASSERT(max_abs_difference(inverse_transform(T) * T, Mat4::Identity()) < 1e-12);
    RC_ASSERT(max_abs_difference(T * inverse_transform(T), Mat4::Identity()) < 1e-12);
    RC_ASSERT(max_abs_difference(inverse_transform(T), T.inverse()) < 1e-11);
  });
}

TEST_CASE("points move along the hand-worked chain", "[EQ-2.7][EQ-2.8][EQ-2.10][ERR-2.4][analytic]") {
  const HandChain chain;
  const Vec3 p_c(0, 0, 2);  // 2 m ahead on the optical axis
  CHECK(max_abs_difference(transform_point(chain.T_b_from_c, p_c), Vec3(3, 0, 0.5)) < 1e-15);
  const Mat4 T_o_from_c = transform_o_from_c(chain.T_o_from_b, chain.T_b_from_c);
  // Nose east: 3 m ahead is 3 m east of (10, 20, −5), 0.5 m lower.
  CHECK(max_abs_difference(point_o_from_c(T_o_from_c, p_c), Vec3(10, 23, -4.5)) < 1e-14);
  // The printed (oT_c)⁻¹·p_c of eq. 2.10 lands elsewhere.
  CHECK(max_abs_difference(transform_point(inverse_transform(T_o_from_c), p_c), Vec3(10, 23, -4.5)) > 1.0);
}

TEST_CASE("the camera-to-world inverse maps world points back into the camera", "[EQ-2.9][analytic]") {
  const HandChain chain;
  const Mat4 T_c_from_o = transform_c_from_o(chain.T_o_from_b, chain.T_b_from_c);
  CHECK(max_abs_difference(transform_point(T_c_from_o, Vec3(10, 23, -4.5)), Vec3(0, 0, 2)) < 1e-14);
}

TEST_CASE("a chain moves points through its links in order, and its inverse reverses the order", "[EQ-2.8][EQ-2.9][EQ-2.10][property]") {
  rc::prop("(AB)^-1 = B^-1 A^-1, (AB)p = A(Bp)", [] {
    const Mat4 A = *fovx::test::any_rigid_transform(), B = *fovx::test::any_rigid_transform();
    const Vec3 p = *fovx::test::vec3_in(-50, 50);
    RC_ASSERT(max_abs_difference(transform_c_from_o(A, B), inverse_transform(transform_o_from_c(A, B))) < 1e-9);
    RC_ASSERT(max_abs_difference(point_o_from_c(transform_o_from_c(A, B), p), transform_point(A, transform_point(B, p))) < 1e-9);
  });
}

TEST_CASE("the laser chain of the hand-worked example", "[EQ-2.11][EQ-2.12][analytic]") {
  const HandChain chain;
  const Mat4 T_b_from_l = transform_b_from_l(chain.T_b_from_c, chain.T_c_from_l);
  CHECK(max_abs_difference(transform_point(T_b_from_l, Vec3(0, 0, 2)), Vec3(3, 0, 0.6)) < 1e-15);
  CHECK(max_abs_difference(point_o_from_l(chain.T_o_from_b, T_b_from_l, Vec3(0, 0, 2)), Vec3(10, 23, -4.4)) < 1e-14);
  CHECK(rejected_argument([&] { point_o_from_l(chain.T_o_from_b, T_b_from_l, Vec3(INFINITY, 0, 0)); }) == "p_l");
}

TEST_CASE("the laser reaches o through the camera and through the carrier alike", "[EQ-2.11][EQ-2.12][property]") {
  rc::prop("T_o_from_b·T_b_from_l·p_l = T_o_from_c·(T_c_from_l·p_l)", [] {
    const Mat4 T_o_from_b = *fovx::test::any_rigid_transform(), T_b_from_c = *fovx::test::any_rigid_transform(),
               T_c_from_l = *fovx::test::any_rigid_transform();
    const Vec3 p_l = *fovx::test::vec3_in(-30, 30);
    const Vec3 via_carrier = point_o_from_l(T_o_from_b, transform_b_from_l(T_b_from_c, T_c_from_l), p_l);
    const Vec3 via_camera = point_o_from_c(transform_o_from_c(T_o_from_b, T_b_from_c), transform_point(T_c_from_l, p_l));
    RC_ASSERT(max_abs_difference(via_carrier, via_camera) < 1e-9);
  });
}
