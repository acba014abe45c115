// spec/conventions.md (Transforms): Transform<To, From> is checked once, composes and inverts as the
// 4×4 equation functions do, and applies to points as EQ-2.7 does.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "fovx/geometry/frame_transform.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;
using fovx::test::max_abs_difference;

TEST_CASE("a transform is checked when it is made from a matrix, naming the argument", "[geometry][analytic]") {
  Mat4 shear = Mat4::Identity();
  shear(0, 1) = 0.1;
  CHECK(fovx::test::rejected_argument([&] { Transform<frame::o, frame::b>::from_matrix(shear, "T_o_from_b"); }) == "T_o_from_b");
  Mat4 last_row = Mat4::Identity();
  last_row(3, 0) = 1e-9;
  CHECK(fovx::test::rejected_argument([&] { Transform<frame::c, frame::o>::from_matrix(last_row, "T_c_from_o"); }) == "T_c_from_o");
  CHECK(fovx::test::rejected_argument([] {
          Transform<frame::b, frame::l>::from_rotation_translation(Mat3::Identity(), Vec3(NAN, 0, 0), "T_b_from_l");
        }) == "T_b_from_l");
  // A quarter turn about z and a shift: by hand.
  Mat3 R;
  R << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const auto T = Transform<frame::o, frame::b>::from_rotation_translation(R, Vec3(1, 2, 3), "T");
  CHECK(max_abs_difference(T * Vec3(1, 0, 0), Vec3(1, 3, 3)) == 0.0);
  CHECK(max_abs_difference(T.inverse() * Vec3(1, 3, 3), Vec3(1, 0, 0)) == 0.0);
}

TEST_CASE("products, inverses and points agree with the 4×4 functions of §2.2", "[geometry][property]") {
  rc::prop("random rigid transforms", [] {
    const Mat4 A = *fovx::test::any_rigid_transform(), B = *fovx::test::any_rigid_transform();
    const Vec3 p = *fovx::test::vec3_in(-100, 100);
    const auto T_o_from_b = Transform<frame::o, frame::b>::from_matrix(A, "A");
    const auto T_b_from_c = Transform<frame::b, frame::c>::from_matrix(B, "B");
    const Transform<frame::o, frame::c> T_o_from_c = T_o_from_b * T_b_from_c;
    RC_ASSERT(max_abs_difference(T_o_from_c.matrix(), compose(A, B)) == 0.0);
    RC_ASSERT(max_abs_difference(T_o_from_b.inverse().matrix(), inverse_transform(A)) == 0.0);
    RC_ASSERT(max_abs_difference(T_o_from_b * p, transform_point(A, p)) == 0.0);
    RC_ASSERT(max_abs_difference(T_o_from_c.inverse() * (T_o_from_c * p), p) < 1e-10);
  });
}
