#pragma once
// spec: EQ-2.16, EQ-2.17 (spec/2.3-sensors.md) — pulsed time-of-flight ranging.

namespace fovx {

/// Speed of light in vacuum (exact by the SI definition); the spec says why air is not modelled.
inline constexpr double kSpeedOfLight_m_s = 299792458.0;

/// Δt = t_d − t_t, detection minus transmission time; t_d ≥ t_t.
/// spec: EQ-2.16
double time_of_flight_s(double t_transmit_s, double t_detect_s);

/// Z = Δt·c/2.
/// spec: EQ-2.17
double range_from_time_of_flight_m(double time_of_flight_s);

/// Δt = 2Z/c, the inverse of EQ-2.17.
/// spec: EQ-2.17
double time_of_flight_from_range_s(double range_m);

}  // namespace fovx
