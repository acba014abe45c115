#include "fovx/rosbag/bag_time.hpp"

#include <cmath>
#include <string>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx::rosbag_io {

bool is_ros_epoch(std::int64_t epoch_s) { return epoch_s >= 0 && epoch_s <= kLatestRosSecond; }

void require_ros_epoch(std::int64_t epoch_s) {
  if (!is_ros_epoch(epoch_s)) {
    throw InvalidArgument("epoch_s", "must lie in ROS's time range, 0 to 4294967295 s (got " + std::to_string(epoch_s) + ")");
  }
}

ros::Time ros_time_of(double t_s, std::int64_t epoch_s) {
  require_finite(t_s, "t_s");
  require_ros_epoch(epoch_s);
  constexpr auto kMaxSeconds = static_cast<double>(kLatestRosSecond);
  if (std::abs(t_s) > kMaxSeconds) throw InvalidArgument("t_s", "lies outside ROS's time range");
  const std::int64_t ns = std::llround(t_s * 1e9);
  std::int64_t seconds = epoch_s + ns / 1'000'000'000;
  std::int64_t nanoseconds = ns % 1'000'000'000;
  if (nanoseconds < 0) {
    nanoseconds += 1'000'000'000;
    seconds -= 1;
  }
  if (seconds < 0 || seconds > kLatestRosSecond || (seconds == 0 && nanoseconds == 0)) {
    throw InvalidArgument("t_s", "gives a ROS time before 1 ns or after 2^32 s with this epoch; choose another epoch");
  }
  return ros::Time(static_cast<std::uint32_t>(seconds), static_cast<std::uint32_t>(nanoseconds));
}

double dataset_time_of(const ros::Time& stamp, std::int64_t epoch_s) {
  require_ros_epoch(epoch_s);
  const std::int64_t ns = (static_cast<std::int64_t>(stamp.sec) - epoch_s) * 1'000'000'000 + stamp.nsec;
  return static_cast<double>(ns) / 1e9;
}

double seconds_between(const ros::Time& later, const ros::Time& earlier) {
  const std::int64_t ns = (static_cast<std::int64_t>(later.sec) - static_cast<std::int64_t>(earlier.sec)) * 1'000'000'000 +
                          (static_cast<std::int64_t>(later.nsec) - static_cast<std::int64_t>(earlier.nsec));
  return static_cast<double>(ns) / 1e9;
}

}  // namespace fovx::rosbag_io
