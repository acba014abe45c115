#pragma once
// Synthetic views of a triangular calibration target for the solver's tests: the corners projected by
// a pinhole camera and the laser plane's crossings of the two legs, exactly, without noise.

#include <optional>

#include "calibration/extrinsic_solver.hpp"
#include "core/random.hpp"
#include "geometry/rigid_transform.hpp"
#include "geometry/rotation.hpp"

namespace fovx::test {

inline Mat3 vga_camera_matrix() {
  Mat3 K;
  K << 580, 0, 319.5, 0, 580, 239.5, 0, 0, 1;
  return K;
}

/// The view of a target with apex A = (0, h) and base corners B = (−w/2, 0), C = (w/2, 0) in its frame t,
/// posed at T_c_from_t; nullopt when the laser plane misses a leg or a point is behind the camera.
inline std::optional<CalibrationView> target_view(const Mat3& K, const Mat4& T_c_from_l, const Mat4& T_c_from_t,
                                                  double base_m = 0.8, double height_m = 0.7) {
  const Vec3 A = transform_point(T_c_from_t, Vec3(0, height_m, 0));
  const Vec3 B = transform_point(T_c_from_t, Vec3(-0.5 * base_m, 0, 0));
  const Vec3 C = transform_point(T_c_from_t, Vec3(0.5 * base_m, 0, 0));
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

/// A random target pose 1.5–4 m before the laser, turned by up to 25° about each axis, with the scan
/// plane crossing the legs between 30 % and 70 % of the height.
inline Mat4 random_target_pose(const Mat4& T_c_from_l, Rng& rng, double height_m = 0.7) {
  const auto u = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform01(); };
  constexpr double deg = 3.14159265358979323846 / 180.0;
  const Vec3 on_plane_c = transform_point(T_c_from_l, Vec3(u(-0.4, 0.4), 0.0, u(1.5, 4.0)));
  Mat3 R_facing;  // t's x right, y up, z towards the camera
  R_facing << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  const Mat3 R = R_facing * rotation_b_from_s(EulerAngles{u(-25, 25) * deg, u(-25, 25) * deg, u(-25, 25) * deg});
  const Vec3 origin = on_plane_c - R * Vec3(0, u(0.3, 0.7) * height_m, 0);
  return homogeneous_transform(R, origin);
}

/// count views that pass target_view.
inline std::vector<CalibrationView> random_views(const Mat3& K, const Mat4& T_c_from_l, int count, Rng& rng) {
  std::vector<CalibrationView> views;
  while (static_cast<int>(views.size()) < count) {
    if (const auto v = target_view(K, T_c_from_l, random_target_pose(T_c_from_l, rng))) views.push_back(*v);
  }
  return views;
}

/// A mounting a few centimetres and degrees off the laser 7 cm below the camera.
inline Mat4 bracket_mounting(double roll_deg = 1.5, double pitch_deg = -2.0, double yaw_deg = 1.0) {
  constexpr double deg = 3.14159265358979323846 / 180.0;
  return homogeneous_transform(rotation_b_from_s(EulerAngles{roll_deg * deg, pitch_deg * deg, yaw_deg * deg}),
                               Vec3(0.012, 0.083, -0.015));
}

}  // namespace fovx::test
