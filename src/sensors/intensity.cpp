#include "fovx/sensors/intensity.hpp"

#include <cmath>
#include <numbers>

#include "fovx/core/require.hpp"

namespace fovx {

double received_intensity(const IntensityInputs& in) {
  require_positive(in.scale, "scale");
  require_non_negative(in.remission, "remission");
  require_in_range(in.incidence_rad, 0.0, 0.5 * std::numbers::pi, "incidence_rad");
  require_positive(in.range_m, "range_m");
  return in.scale * in.remission * std::cos(in.incidence_rad) / (in.range_m * in.range_m);
}

}  // namespace fovx
