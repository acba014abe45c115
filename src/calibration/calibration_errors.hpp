#pragma once
// spec: ALG-calibration-errors (spec/3.1-calibration.md) — the error measures of §3.1.5 and Fig. 3.10:
// the absolute errors of the translation's three components and of the three Euler angles, each
// triple reduced to its mean; and, for a reader, the size of the translation error and the angle of
// the rotation error.

#include "fovx/geometry/types.hpp"

namespace fovx {

struct CalibrationErrors {
  double translation_m = 0.0;       ///< ε_t of one run: mean of |Δt_x|, |Δt_y|, |Δt_z|
  double rotation_deg = 0.0;        ///< ε_Φ of one run: mean of |ΔΦ|, |ΔΘ|, |ΔΨ|, each wrapped to [0°, 180°]
  double translation_norm_m = 0.0;  ///< ‖Δt‖
  double rotation_angle_deg = 0.0;  ///< the angle of R_estimateᵀ·R_truth, [0°, 180°]
};

/// The errors of an estimated T_c_from_l against the true one. The Euler angles are those of EQ-2.4
/// (ALG-euler-from-rotation) of each rotation; both must be rigid transforms (InvalidArgument
/// naming the argument). The study averages these over its runs: the mean over runs of a mean over
/// components is the mean over components of the per-component means that §3.1.5 describes.
/// spec: ALG-calibration-errors
CalibrationErrors calibration_errors(const Mat4& estimate, const Mat4& truth);

}  // namespace fovx
