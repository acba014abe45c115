#pragma once
// `fovx calibrate`'s result in the forms other tools read (docs/calibration.md, "The result file"):
// the matrix, a quaternion and Euler angles, the standard deviations of the six parameters, ROS's
// static_transform_publisher line and URDF joint in REP-103's frames (spec/conventions.md), and a
// YAML file that OpenCV's cv::FileStorage reads.

#include <nlohmann/json.hpp>
#include <string>

#include "fovx/calibration/parameter_uncertainty.hpp"

namespace fovx::cli {

struct CalibrationReport {
  Mat4 T_c_from_l = Mat4::Identity();
  CalibrationUncertainty uncertainty;
  double rms_residual_px = 0.0;
  int views = 0;
};

/// The JSON fields beside T_c_from_l: quaternion_c_from_l_wxyz, euler_c_from_l_deg, standard_deviations
/// and ros.
nlohmann::ordered_json calibration_forms_json(const CalibrationReport& report);

/// The same in cv::FileStorage's YAML layout (matrices as !!opencv-matrix).
std::string calibration_yaml(const CalibrationReport& report);

}  // namespace fovx::cli
