#pragma once
// spec: spec/2.3-sensors.md, "Sensor presets" — the sensors of Table 4.2.

#include <string_view>

#include "fovx/sensors/camera_model.hpp"

namespace fovx {

/// A single-plane laser scanner; beam i points at beam_angle(i) in the l frame (EQ-2.19's p_l(z, φ)).
struct LineScannerPreset {
  std::string_view name;
  double field_of_view_rad;
  int beam_count;
  double scan_rate_hz;
  double max_range_m;
  double wavelength_m;
  double angular_step_rad() const { return field_of_view_rad / (beam_count - 1); }
  /// φ_i = −fov/2 + i·step, from the viewing axis z towards +x.
  /// spec: ALG-line-scanner-point
  double beam_angle_rad(int beam_index) const;
  /// Time between two beams: one angular step of a mirror turning a full revolution per scan.
  double beam_time_increment_s() const;
};

/// A monocular camera with square pixels and the principal point at the image centre.
struct CameraPreset {
  std::string_view name;
  int width_px;
  int height_px;
  double frame_rate_hz;
  double focal_length_px;
  CameraIntrinsics intrinsics() const;
  double horizontal_field_of_view_rad() const;
  double vertical_field_of_view_rad() const;
};

/// Hokuyo UTM-30LX (Table 4.2): 270°, 1081 beams, 40 Hz, 30 m, 950 nm.
LineScannerPreset hokuyo_utm_30lx();
/// ImagingSource DMK 21F04 (Table 4.2): 640 × 480 px, 30 Hz, focal length 580 px (ERR-2.14 on its field of view).
CameraPreset imagingsource_dmk_21f04();

}  // namespace fovx
