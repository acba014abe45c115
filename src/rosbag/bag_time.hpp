#pragma once
// Dataset times (seconds on the carrier's clock, docs/dataset.md) against ROS times (seconds and
// nanoseconds since an epoch): ROS time = epoch + dataset time, to the nanosecond (docs/rosbag.md).

#include <ros/time.h>
#include <cstdint>

namespace fovx::rosbag_io {

/// The latest whole second a ros::Time holds (its seconds are 32 bits unsigned).
inline constexpr std::int64_t kLatestRosSecond = 4294967295;

/// Whether epoch_s lies in ROS's time range, 0 … 2³² − 1 s. The conversions below take no other: beyond
/// it a stamp's distance from the epoch overflows 64-bit nanoseconds and gives wrong times silently.
bool is_ros_epoch(std::int64_t epoch_s);

/// An InvalidArgument naming epoch_s when it is no ROS epoch (is_ros_epoch).
void require_ros_epoch(std::int64_t epoch_s);

/// epoch_s + t_s rounded to the nearest nanosecond. An InvalidArgument names t_s when it is not finite
/// or the sum lies outside ROS's time range (1 ns … 2³² s), epoch_s when it is no ROS epoch.
ros::Time ros_time_of(double t_s, std::int64_t epoch_s);

/// stamp − epoch_s in seconds: exact to the nanosecond the stamp holds, then rounded once to a double.
/// An InvalidArgument names epoch_s when it is no ROS epoch.
double dataset_time_of(const ros::Time& stamp, std::int64_t epoch_s);

/// later − earlier in seconds, from the exact difference in nanoseconds. ROS's own Time − Time throws
/// std::runtime_error where the difference leaves ±2³¹ s, which two stamps of a damaged bag can reach
/// (fuzz target bag, fixtures/fuzz/bag/regression-duration-range).
double seconds_between(const ros::Time& later, const ros::Time& earlier);

}  // namespace fovx::rosbag_io
