#include "fovx/sensors/time_of_flight.hpp"

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {

double time_of_flight_s(double t_transmit_s, double t_detect_s) {
  require_finite(t_transmit_s, "t_transmit_s");
  require_finite(t_detect_s, "t_detect_s");
  if (t_detect_s < t_transmit_s) throw InvalidArgument("t_detect_s", "lies before the transmission time t_transmit_s");
  return t_detect_s - t_transmit_s;
}

double range_from_time_of_flight_m(double time_of_flight_s) {
  require_non_negative(time_of_flight_s, "time_of_flight_s");
  return 0.5 * time_of_flight_s * kSpeedOfLight_m_s;
}

double time_of_flight_from_range_s(double range_m) {
  require_non_negative(range_m, "range_m");
  return 2.0 * range_m / kSpeedOfLight_m_s;
}

}  // namespace fovx
