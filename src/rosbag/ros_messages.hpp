#pragma once
// The ROS1 message types fovx reads and writes, instantiated with an allocator that C++20 can build:
// ROS1's generated messages and their serialisers ask every ContainerAllocator for a member template
// rebind, which std::allocator lost in C++20. The types are ROS's own (same fields, same MD5 sums and
// wire format: ROS's Python reader reads the bags, tests/cli/bag_round_trip.sh); only their containers
// use RebindingAllocator. Strings in them are therefore not std::string: convert with text_of.

#include <console_bridge/console.h>
#include <ros/exception.h>
#include <memory>
#include <string>

#include "fovx/rosbag/bag_file_check.hpp"

namespace fovx::rosbag_io {

/// rosbag_storage reports through console_bridge on stderr as well as by exception; fovx says what went
/// wrong once, in its own message, so the library's own lines are switched off.
inline void silence_rosbag_console() { console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE); }

/// An array of a message that would hold more bytes than any chunk (kMaxChunkBytes): the message is damaged.
struct MessageArrayTooLarge : ros::Exception {
  using ros::Exception::Exception;
};

/// ROS's deserialiser sizes an array by its length field before it checks that the message holds the
/// bytes, so four bytes claiming 2^32 elements made it allocate gigabytes (fuzz target bag,
/// fixtures/fuzz/bag/regression-oom-array-length). A message lies in one chunk, which the structure
/// check bounds, and every array of the messages fovx reads holds elements as large as their bytes on
/// the wire: an allocation beyond kMaxChunkBytes is refused before it is made.
template <typename T>
struct RebindingAllocator : std::allocator<T> {
  using std::allocator<T>::allocator;
  template <typename U>
  struct rebind {
    using other = RebindingAllocator<U>;
  };
  T* allocate(std::size_t n) {
    if (n > kMaxChunkBytes / sizeof(T)) {
      throw MessageArrayTooLarge("claims an array of " + std::to_string(n) + " × " + std::to_string(sizeof(T)) +
                                 " bytes, more than a chunk may hold (" + std::to_string(kMaxChunkBytes) + " bytes)");
    }
    return std::allocator<T>::allocate(n);
  }
};

}  // namespace fovx::rosbag_io

#include <geometry_msgs/TwistStamped.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/NavSatFix.h>
#include <std_msgs/String.h>

namespace fovx::rosbag_io::msg {

using Allocator = RebindingAllocator<void>;
using Header = std_msgs::Header_<Allocator>;
using String = std_msgs::String_<Allocator>;
using LaserScan = sensor_msgs::LaserScan_<Allocator>;
using Image = sensor_msgs::Image_<Allocator>;
using CameraInfo = sensor_msgs::CameraInfo_<Allocator>;
using NavSatFix = sensor_msgs::NavSatFix_<Allocator>;
using NavSatStatus = sensor_msgs::NavSatStatus_<Allocator>;
using Imu = sensor_msgs::Imu_<Allocator>;
using Vector3 = geometry_msgs::Vector3_<Allocator>;
using TwistStamped = geometry_msgs::TwistStamped_<Allocator>;

/// A message's string as a std::string.
template <typename Text>
std::string text_of(const Text& text) {
  return std::string(text.begin(), text.end());
}

}  // namespace fovx::rosbag_io::msg
