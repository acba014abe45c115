#pragma once
// The topics and frames of a ROS1 bag as fovx writes and reads it (docs/rosbag.md). The defaults are
// the names the common ROS drivers publish (urg_node, usb_cam / image_pipeline, nmea_navsat_driver,
// IMU drivers); every topic can be chosen by option.

#include <cstdint>
#include <functional>
#include <string>

namespace fovx::rosbag_io {

struct BagTopics {
  std::string scan = "/scan";                       ///< sensor_msgs/LaserScan
  std::string image = "/camera/image_raw";          ///< sensor_msgs/Image
  std::string camera_info = "/camera/camera_info";  ///< sensor_msgs/CameraInfo
  std::string fix = "/fix";                         ///< sensor_msgs/NavSatFix
  std::string imu = "/imu/data";                    ///< sensor_msgs/Imu
  std::string velocity = "/vel";                    ///< geometry_msgs/TwistStamped, ENU
  std::string dataset = "/fovx/dataset";            ///< std_msgs/String: the manifest and the epoch
};

/// Progress of a long import or export: done of total items of stage.
using BagProgress = std::function<void(const std::string& stage, long long done, long long total)>;

/// The frame ids of the messages fovx writes (REP-103, REP-105).
namespace frame_ids {
inline constexpr const char* laser = "laser";
inline constexpr const char* camera = "camera_optical_frame";
inline constexpr const char* body = "base_link";
inline constexpr const char* world = "enu";
}  // namespace frame_ids

/// The content of the dataset topic's one message: format name and version.
inline constexpr const char* kBagFormat = "fovx-bag";
inline constexpr int kBagFormatVersion = 1;

}  // namespace fovx::rosbag_io
