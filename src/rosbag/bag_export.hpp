#pragma once
// fovx export-bag: a dataset (docs/dataset.md) as a ROS1 bag written with ROS's own rosbag_storage,
// so that the data play in ROS tools (docs/rosbag.md).

#include <cstdint>
#include <filesystem>

#include "fovx/dataset/dataset.hpp"
#include "fovx/rosbag/bag_topics.hpp"

namespace fovx::rosbag_io {

struct ExportOptions {
  BagTopics topics;
  std::int64_t epoch_s = 1'000'000'000;  ///< ROS time of the dataset's t = 0
};

struct ExportSummary {
  int scans = 0, frames = 0, navigation = 0;
};

/// Writes data into bag_file (through a temporary bag_file.partial-PID-N, renamed when complete): one message on the
/// dataset topic, a LaserScan per scan, an Image and a CameraInfo per frame, a NavSatFix, an Imu and a
/// TwistStamped per navigation solution. Throws FileError naming the file that cannot be read or
/// written, InvalidArgument for a time outside ROS's range.
ExportSummary export_bag(const dataset::Dataset& data, const std::filesystem::path& bag_file, const ExportOptions& options,
                         const BagProgress& progress = {});

}  // namespace fovx::rosbag_io
