#pragma once
// The structure of a ROS1 bag (format 2.0) walked before rosbag_storage reads it, as map/map_file_check
// does for OctoMap's files: rosbag_storage allocates what a record's length fields say and reads the
// counts an index claims, so a few bytes of a damaged or hostile file make it allocate gigabytes or read
// past a record (fuzz target bag). After this check every length lies within the file, every
// uncompressed chunk within itself, every field of a connection's data within that data, every
// index's count matches its data, and no compressed chunk claims more than kMaxChunkBytes.

#include <cstdint>
#include <filesystem>

namespace fovx::rosbag_io {

/// The largest uncompressed chunk accepted (rosbag records 768 KiB chunks; one message of a 4K colour
/// image is 25 MiB), and so the largest array of a message read (ros_messages.hpp).
inline constexpr std::uint64_t kMaxChunkBytes = 256ull << 20;

/// Throws FileError naming file and the byte offset of the first record that breaks the format.
void check_bag_structure(const std::filesystem::path& file);

}  // namespace fovx::rosbag_io
