#pragma once
// Helpers for the solver's tests: a camera, a bracket-like mounting, and sets of exact views.

#include "fovx/calibration/synthetic_views.hpp"
#include "fovx/core/random.hpp"
#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/geometry/rotation.hpp"

namespace fovx::test {

inline Mat3 vga_camera_matrix() {
  Mat3 K;
  K << 580, 0, 319.5, 0, 580, 239.5, 0, 0, 1;
  return K;
}

/// count exact views of random target poses.
inline std::vector<CalibrationView> random_views(const Mat3& K, const Mat4& T_c_from_l, int count, Rng& rng) {
  std::vector<CalibrationView> views;
  while (static_cast<int>(views.size()) < count) {
    if (const auto v = exact_target_view(K, T_c_from_l, random_target_pose(T_c_from_l, rng))) views.push_back(*v);
  }
  return views;
}

/// A mounting a few centimetres and degrees off the laser 7 cm below the camera.
inline Mat4 bracket_mounting(double roll_deg = 1.5, double pitch_deg = -2.0, double yaw_deg = 1.0) {
  constexpr double deg = 3.14159265358979323846 / 180.0;
  return homogeneous_transform(rotation_b_from_s(EulerAngles{roll_deg * deg, pitch_deg * deg, yaw_deg * deg}), Vec3(0.012, 0.083, -0.015));
}

}  // namespace fovx::test
