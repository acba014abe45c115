#pragma once
// spec: spec/conventions.md (Transforms) — a rigid transform that knows its frames: Transform<To, From>
// maps From-coordinates to To-coordinates (T_to_from_from) and is the pose of From in To. It is checked
// once, when it is made from a matrix, so that code applying it to many points does not check it again;
// composing transforms whose inner frames do not match does not compile.

#include <string_view>

#include "fovx/core/require.hpp"
#include "fovx/geometry/types.hpp"

namespace fovx {

/// The frames of spec/conventions.md as types.
// Each frame knows the name of a point in it, for the messages of functions generic in the frame.
namespace frame {
struct o {
  static constexpr const char* point_name = "p_o";
};  ///< local world (NED)
struct b {
  static constexpr const char* point_name = "p_b";
};  ///< body (carrier)
struct c {
  static constexpr const char* point_name = "p_c";
};  ///< camera
struct l {
  static constexpr const char* point_name = "p_l";
};  ///< laser scanner
}  // namespace frame

template <typename To, typename From>
class Transform {
public:
  /// The identity, for frames that coincide.
  Transform() : T_(Mat4::Identity()) {}

  /// Checks the matrix as spec/conventions.md demands (rotation block, finite translation, last row
  /// 0 0 0 1) and throws InvalidArgument naming argument otherwise.
  static Transform from_matrix(const Mat4& T, std::string_view argument) {
    require_rigid_transform(T, argument);
    return Transform(T);
  }

  /// [R t; 0 0 0 1] from a rotation R_to_from_from (checked as spec/conventions.md demands) and the
  /// position t of From's origin in To (finite); argument names the pair in an error.
  static Transform from_rotation_translation(const Mat3& R, const Vec3& t, std::string_view argument) {
    require_rotation(R, argument);
    require_finite(t, argument);
    Mat4 T = Mat4::Identity();
    T.topLeftCorner<3, 3>() = R;
    T.topRightCorner<3, 1>() = t;
    return Transform(T);
  }

  /// p_to = R·p_from + t.
  Vec3 operator*(const Vec3& p_from) const { return T_.topLeftCorner<3, 3>() * p_from + T_.topRightCorner<3, 1>(); }

  /// T_to_from_inner = T_to_from_from · T_from_from_inner (the 4×4 product, as EQ-2.8 composes).
  template <typename Inner>
  Transform<To, Inner> operator*(const Transform<From, Inner>& T_from_from_inner) const {
    return Transform<To, Inner>::trusted(T_ * T_from_from_inner.matrix());
  }

  /// The inverse [Rᵀ −Rᵀt; 0 1] (EQ-2.6).
  Transform<From, To> inverse() const {
    Mat4 inverse = Mat4::Identity();
    const Mat3 R_transposed = T_.topLeftCorner<3, 3>().transpose();
    inverse.topLeftCorner<3, 3>() = R_transposed;
    inverse.topRightCorner<3, 1>() = -R_transposed * T_.topRightCorner<3, 1>();
    return Transform<From, To>::trusted(inverse);
  }

  const Mat4& matrix() const { return T_; }
  Mat3 rotation() const { return T_.topLeftCorner<3, 3>(); }
  /// The position of From's origin in To.
  Vec3 translation() const { return T_.topRightCorner<3, 1>(); }

private:
  template <typename, typename>
  friend class Transform;
  explicit Transform(const Mat4& T) : T_(T) {}
  // Products and inverses of checked transforms are rigid by construction.
  static Transform trusted(const Mat4& T) { return Transform(T); }

  Mat4 T_;
};

}  // namespace fovx
