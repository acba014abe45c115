#include "fovx/cli/calibration_formats.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <iomanip>
#include <opencv2/core/eigen.hpp>
#include <opencv2/core/persistence.hpp>
#include <sstream>

#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/geometry/ros_frames.hpp"
#include "fovx/geometry/rotation.hpp"

namespace fovx::cli {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;
constexpr const char* kRosCameraFrame = "camera_optical_frame";
constexpr const char* kRosLaserFrame = "laser";

// T_c_from_rl (spec/conventions.md, "ROS frames"): the laser frame's pose in the optical frame.
Mat4 ros_mounting(const Mat4& T_c_from_l) { return T_c_from_l * homogeneous_transform(rotation_l_from_ros_laser(), Vec3::Zero()); }

std::string joined(const std::vector<double>& values) {
  std::ostringstream out;
  out << std::setprecision(9);
  for (std::size_t k = 0; k < values.size(); ++k) out << (k ? " " : "") << values[k];
  return out.str();
}

// x y z qx qy qz qw, the order of static_transform_publisher.
std::vector<double> translation_and_quaternion(const Mat4& T) {
  const Eigen::Quaterniond q(Mat3(T.topLeftCorner<3, 3>()));
  return {T(0, 3), T(1, 3), T(2, 3), q.x(), q.y(), q.z(), q.w()};
}

std::vector<double> roll_pitch_yaw_rad(const Mat4& T) {
  const EulerAngles e = euler_from_rotation(T.topLeftCorner<3, 3>()).euler;
  return {e.phi_rad, e.theta_rad, e.psi_rad};
}

nlohmann::ordered_json ros_json(const Mat4& T_c_from_l) {
  const Mat4 T = ros_mounting(T_c_from_l);
  const std::vector<double> tq = translation_and_quaternion(T), rpy = roll_pitch_yaw_rad(T);
  const std::string xyz = joined({T(0, 3), T(1, 3), T(2, 3)});
  return {{"parent_frame", kRosCameraFrame},
          {"child_frame", kRosLaserFrame},
          {"static_transform_publisher",
           "rosrun tf2_ros static_transform_publisher " + joined(tq) + " " + kRosCameraFrame + " " + kRosLaserFrame},
          {"urdf_joint", "<joint name=\"" + std::string(kRosCameraFrame) + "_to_" + kRosLaserFrame + "\" type=\"fixed\"><parent link=\"" +
                             kRosCameraFrame + "\"/><child link=\"" + kRosLaserFrame + "\"/><origin xyz=\"" + xyz + "\" rpy=\"" +
                             joined(rpy) + "\"/></joint>"}};
}

}  // namespace

nlohmann::ordered_json calibration_forms_json(const CalibrationReport& report) {
  const Eigen::Quaterniond q(Mat3(report.T_c_from_l.topLeftCorner<3, 3>()));
  const std::vector<double> rpy = roll_pitch_yaw_rad(report.T_c_from_l);
  const auto& u = report.uncertainty;
  return {{"quaternion_c_from_l_wxyz", {q.w(), q.x(), q.y(), q.z()}},
          {"euler_c_from_l_deg", {{"phi", rpy[0] * kDeg}, {"theta", rpy[1] * kDeg}, {"psi", rpy[2] * kDeg}}},
          {"standard_deviations",
           {{"rotation_vector_rad", {u.sigma_rotation_vector_rad.x(), u.sigma_rotation_vector_rad.y(), u.sigma_rotation_vector_rad.z()}},
            {"translation_m", {u.sigma_translation_m.x(), u.sigma_translation_m.y(), u.sigma_translation_m.z()}}}},
          {"ros", ros_json(report.T_c_from_l)}};
}

std::string calibration_yaml(const CalibrationReport& report) {
  cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  cv::Mat T, T_ros, covariance;
  cv::eigen2cv(report.T_c_from_l, T);
  cv::eigen2cv(ros_mounting(report.T_c_from_l), T_ros);
  cv::eigen2cv(Eigen::MatrixXd(report.uncertainty.covariance), covariance);
  const Eigen::Quaterniond q(Mat3(report.T_c_from_l.topLeftCorner<3, 3>()));
  fs << "T_c_from_l" << T;
  fs << "quaternion_c_from_l_wxyz" << std::vector<double>{q.w(), q.x(), q.y(), q.z()};
  fs << "euler_c_from_l_rad" << roll_pitch_yaw_rad(report.T_c_from_l);
  fs << "covariance_rotation_vector_translation" << covariance;
  fs << "T_camera_optical_frame_from_laser" << T_ros;
  fs << "rms_residual_px" << report.rms_residual_px;
  fs << "views" << report.views;
  return fs.releaseAndGetString();
}

}  // namespace fovx::cli
