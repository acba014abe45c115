#pragma once
// Dataset times (seconds on the carrier's clock, docs/dataset.md) against ROS times (seconds and
// nanoseconds since an epoch): ROS time = epoch + dataset time, to the nanosecond (docs/rosbag.md).

#include <cstdint>
#include <ros/time.h>

namespace fovx::rosbag_io {

/// epoch_s + t_s rounded to the nearest nanosecond. An InvalidArgument names t_s when it is not finite
/// or the sum lies outside ROS's time range (1 ns … 2³² s).
ros::Time ros_time_of(double t_s, std::int64_t epoch_s);

/// stamp − epoch_s in seconds: exact to the nanosecond the stamp holds, then rounded once to a double.
double dataset_time_of(const ros::Time& stamp, std::int64_t epoch_s);

/// later − earlier in seconds, from the exact difference in nanoseconds. ROS's own Time − Time throws
/// std::runtime_error where the difference leaves ±2³¹ s, which two stamps of a damaged bag can reach
/// (fuzz target bag, fixtures/fuzz/bag/regression-duration-range).
double seconds_between(const ros::Time& later, const ros::Time& earlier);

}  // namespace fovx::rosbag_io
