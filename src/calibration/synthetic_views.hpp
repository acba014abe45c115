#pragma once
// Exact views of the triangular target for the solver's tests and for the study of Fig. 3.10: the
// corners projected by a pinhole camera and where the laser plane crosses the two legs.

#include <optional>

#include "fovx/calibration/extrinsic_solver.hpp"
#include "fovx/core/random.hpp"

namespace fovx {

/// The black triangle: apex A = (0, height) and base corners B = (−base/2, 0), C = (base/2, 0) in its
/// frame t (x along the base, y towards the apex, z towards the sensors).
struct TargetTriangle {
  double base_m = 0.8;
  double height_m = 0.7;
};

/// The exact view of the target posed at T_c_from_t; nullopt when the laser plane misses a leg or a
/// corner lies behind the camera.
std::optional<CalibrationView> exact_target_view(const Mat3& K, const Mat4& T_c_from_l, const Mat4& T_c_from_t,
                                                 const TargetTriangle& target = {});

/// A random pose 1.5–4 m before the laser, turned by up to 25° about each axis, the scan plane crossing
/// the legs between 30 % and 70 % of the height.
Mat4 random_target_pose(const Mat4& T_c_from_l, Rng& rng, const TargetTriangle& target = {});

}  // namespace fovx
