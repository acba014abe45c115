#include "fovx/calibration/synthetic_views.hpp"

#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/geometry/rotation.hpp"

namespace fovx {

std::optional<CalibrationView> exact_target_view(const Mat3& K, const Mat4& T_c_from_l, const Mat4& T_c_from_t,
                                                 const TargetTriangle& target) {
  const Vec3 A = transform_point(T_c_from_t, Vec3(0, target.height_m, 0));
  const Vec3 B = transform_point(T_c_from_t, Vec3(-0.5 * target.base_m, 0, 0));
  const Vec3 C = transform_point(T_c_from_t, Vec3(0.5 * target.base_m, 0, 0));
  if (A.z() <= 0 || B.z() <= 0 || C.z() <= 0) return std::nullopt;
  const auto project = [&](const Vec3& p) { return Vec2((K * p).head<2>() / (K * p).z()); };
  const Mat4 T_l_from_c = inverse_transform(T_c_from_l);
  const auto crossing_l = [&](const Vec3& from, const Vec3& to) -> std::optional<Vec3> {
    const Vec3 p = transform_point(T_l_from_c, from), q = transform_point(T_l_from_c, to);
    if ((p.y() > 0) == (q.y() > 0)) return std::nullopt;
    return Vec3(p + (p.y() / (p.y() - q.y())) * (q - p));
  };
  const auto E = crossing_l(B, A), F = crossing_l(C, A);
  if (!E || !F) return std::nullopt;
  return CalibrationView{project(A), project(B), project(C), *E, *F};
}

Mat4 random_target_pose(const Mat4& T_c_from_l, Rng& rng, const TargetTriangle& target) {
  const auto u = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform01(); };
  constexpr double deg = 3.14159265358979323846 / 180.0;
  const Vec3 on_plane_c = transform_point(T_c_from_l, Vec3(u(-0.4, 0.4), 0.0, u(1.5, 4.0)));
  Mat3 R_facing;  // t's x right, y up, z towards the camera
  R_facing << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  const Mat3 R = R_facing * rotation_b_from_s(EulerAngles{u(-25, 25) * deg, u(-25, 25) * deg, u(-25, 25) * deg});
  const Vec3 origin = on_plane_c - R * Vec3(0, u(0.3, 0.7) * target.height_m, 0);
  return homogeneous_transform(R, origin);
}

}  // namespace fovx
