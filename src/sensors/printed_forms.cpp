#include "fovx/sensors/printed_forms.hpp"

namespace fovx::printed {

Vec2 decentering_distortion_eq_2_37(const DistortionCoefficients& k, const Vec2& q) {
  const double x = q.x(), y = q.y(), r2 = q.squaredNorm();
  return Vec2(k.B1 * (r2 + 2 * x * y) + k.B2 * x * y, k.B2 * (r2 + 2 * y * y) + k.B1 * x * y);
}

}  // namespace fovx::printed
