#pragma once
// The formulas of §2.3 exactly as the dissertation prints them, kept so that a reviewer can compare
// them with what fovx implements. Nothing in the pipeline calls these; see spec/errata.md.

#include "fovx/sensors/distortion.hpp"

namespace fovx::printed {

/// Eq. 2.37 as printed: Δx = B1(r² + 2xy) + B2·xy, Δy = B2(r² + 2yy) + B1·xy. ERR-2.13.
Vec2 decentering_distortion_eq_2_37(const DistortionCoefficients& k, const Vec2& q_centred_px);

}  // namespace fovx::printed
