#pragma once
// fovx import-bag: a ROS1 bag (read with ROS's own rosbag_storage) as a dataset (docs/dataset.md,
// docs/rosbag.md): laser scans, camera frames and the camera from CameraInfo, navigation from
// NavSatFix + Imu + TwistStamped, all converted from ROS's frames (REP-103) and times.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fovx/rosbag/bag_topics.hpp"

namespace fovx::rosbag_io {

struct ImportOptions {
  BagTopics topics;
  std::optional<std::int64_t> epoch_s;  ///< default: the dataset topic's, else the earliest stamp's whole second
  double pairing_window_s = 0.02;       ///< how much older than a fix its Imu and TwistStamped may be
  /// The import streams the camera frames (one image at a time) and holds the other topics' messages:
  /// at most this many bytes of those (as the bag records their sizes, decompressed), so that a small bag
  /// of compressed chunks cannot ask for more memory (docs/rosbag.md). 4 GiB: about three hours of the
  /// Hokuyo's scans at 40 Hz (1081 ranges and intensities, 8.7 kB a scan).
  std::uint64_t max_held_bytes = std::uint64_t{4} << 30;
  /// All messages on the imported topics together, decompressed: this bounds the work. 64 GiB: two
  /// hours of the DMK 21F04's 640 × 480 px at 30 Hz.
  std::uint64_t max_read_bytes = std::uint64_t{64} << 30;
};

/// What the import did with what it could not take as it was (docs/rosbag.md, "Import").
struct ImportSummary {
  int scans = 0, frames = 0, navigation = 0;
  std::int64_t epoch_s = 0;
  bool manifest_from_bag = false;         ///< the bag held fovx's dataset topic
  long long readings_outside_limits = 0;  ///< finite ranges outside [range_min, range_max]: nan (REP-117)
  long long intensities_replaced = 0;     ///< negative or non-finite intensities: 0
  int fixes_without_solution = 0;         ///< NavSatFix with status NO_FIX: skipped
  int fixes_unpaired = 0;                 ///< no Imu or TwistStamped within the pairing window: skipped
  int publications_before_validity = 0;   ///< bag time before the stamp: published at the stamp
};

/// One topic of a bag: its message type and count.
struct TopicListing {
  std::string topic, type;
  std::uint32_t messages = 0;
};

/// The topics of bag_file. Throws FileError naming the file when it is not a readable ROS1 bag.
std::vector<TopicListing> bag_topics(const std::filesystem::path& bag_file);

/// Reads bag_file and writes the dataset into directory (as fovx simulate does: built beside it, then
/// swapped in; only an empty directory or a fovx dataset is replaced). Throws FileError naming the bag,
/// the topic and the message for what cannot be imported.
ImportSummary import_bag(const std::filesystem::path& bag_file, const std::filesystem::path& directory, const ImportOptions& options,
                         const BagProgress& progress = {});

}  // namespace fovx::rosbag_io
