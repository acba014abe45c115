#include "fovx/sensors/presets.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "fovx/core/invalid_argument.hpp"

namespace fovx {

double LineScannerPreset::beam_angle_rad(int beam_index) const {
  if (beam_index < 0 || beam_index >= beam_count) {
    throw InvalidArgument("beam_index", "must lie in [0, " + std::to_string(beam_count - 1) + "]");
  }
  return -0.5 * field_of_view_rad + beam_index * angular_step_rad();
}

double LineScannerPreset::beam_time_increment_s() const { return angular_step_rad() / (2.0 * std::numbers::pi * scan_rate_hz); }

CameraIntrinsics CameraPreset::intrinsics() const {
  CameraIntrinsics in;
  in.pixel_pitch_x_m = in.pixel_pitch_y_m = 5.6e-6;
  in.camera_constant_m = focal_length_px * in.pixel_pitch_x_m;
  in.axis_angle_rad = 0.5 * std::numbers::pi;
  in.x0_px = 0.5 * (width_px - 1);
  in.y0_px = 0.5 * (height_px - 1);
  return in;
}

double CameraPreset::horizontal_field_of_view_rad() const { return 2.0 * std::atan(0.5 * width_px / focal_length_px); }
double CameraPreset::vertical_field_of_view_rad() const { return 2.0 * std::atan(0.5 * height_px / focal_length_px); }

LineScannerPreset hokuyo_utm_30lx() {
  return LineScannerPreset{"Hokuyo UTM-30LX", 270.0 * std::numbers::pi / 180.0, 1081, 40.0, 30.0, 950e-9};
}

CameraPreset imagingsource_dmk_21f04() { return CameraPreset{"ImagingSource DMK 21F04", 640, 480, 30.0, 580.0}; }

}  // namespace fovx
