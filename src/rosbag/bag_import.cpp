#include "fovx/rosbag/bag_import.hpp"

#include <ros/exception.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/image_encodings.h>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "fovx/core/file_error.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/located_json.hpp"
#include "fovx/core/require.hpp"
#include "fovx/core/text_table.hpp"
#include "fovx/dataset/dataset_directory.hpp"
#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/dataset/dataset_writer.hpp"
#include "fovx/geometry/local_frame.hpp"
#include "fovx/geometry/ros_frames.hpp"
#include "fovx/rosbag/bag_file_check.hpp"
#include "fovx/rosbag/bag_time.hpp"
#include "fovx/rosbag/ros_messages.hpp"

namespace fovx::rosbag_io {
namespace {

namespace fs = std::filesystem;
namespace enc = sensor_msgs::image_encodings;

// A message of one topic with the time the bag recorded it at (its arrival).
template <typename Message>
struct Received {
  ros::Time bag_time;
  typename Message::ConstPtr message;
};

template <typename Message>
using Stream = std::vector<Received<Message>>;

// A camera frame as the first pass saw it: its stamp and its place among the image topic's messages in
// the bag's order. The frames are streamed: the second pass reads each image again and writes it.
struct FrameStamp {
  ros::Time stamp;
  std::size_t bag_position = 0;
};

struct BagContent {
  std::optional<std::string> dataset_text;
  Stream<msg::LaserScan> scans;
  std::vector<FrameStamp> frames;
  Stream<msg::CameraInfo> camera_infos;
  Stream<msg::NavSatFix> fixes;
  Stream<msg::Imu> imus;
  Stream<msg::TwistStamped> velocities;
};

class BagError {
public:
  explicit BagError(const fs::path& bag) : bag_(bag) {}
  [[noreturn]] void fail(const std::string& topic, std::size_t message, const std::string& reason) const {
    throw FileError(bag_, 0, "", topic + " message " + std::to_string(message) + ": " + reason);
  }
  [[noreturn]] void fail(const std::string& reason) const { throw FileError(bag_, 0, "", reason); }

private:
  fs::path bag_;
};

// rosbag's errors (a bad header, a truncated chunk, a message shorter than its type) as a FileError.
template <typename Read>
auto read_translating(const fs::path& file, Read read) {
  try {
    return read();
  } catch (const ros::Exception& e) {
    throw FileError(file, 0, "", std::string("is not a readable ROS1 bag (rosbag: ") + e.what() + ")");
  }
}

void open_bag(rosbag::Bag& bag, const fs::path& file) {
  if (!fs::is_regular_file(file)) throw FileError(file, 0, "", fs::exists(file) ? "is not a regular file" : "does not exist");
  silence_rosbag_console();
  check_bag_structure(file);
  read_translating(file, [&] { bag.open(file.string(), rosbag::bagmode::Read); });
}

std::map<std::string, std::string> topic_types(const rosbag::Bag& bag) {
  rosbag::View view(bag);
  std::map<std::string, std::string> types;
  for (const rosbag::ConnectionInfo* c : view.getConnections()) types[c->topic] = c->datatype;
  return types;
}

std::string topic_list(const std::map<std::string, std::string>& types) {
  std::string list;
  for (const auto& [topic, type] : types) list += (list.empty() ? "" : ", ") + topic + " (" + type + ")";
  return list.empty() ? "none" : list;
}

// A topic the import needs must be in the bag with the expected type.
void require_topic(const std::map<std::string, std::string>& types, const std::string& topic, const std::string& type,
                   const std::string& option, const BagError& error) {
  const auto it = types.find(topic);
  if (it == types.end()) {
    error.fail("has no topic " + topic + " (" + type + "); choose one with " + option + ". The bag's topics: " + topic_list(types));
  }
  if (it->second != type) error.fail("topic " + topic + " holds " + it->second + ", not " + type + " (" + option + ")");
}

// Message number k of its topic, deserialised.
template <typename Message>
typename Message::ConstPtr instantiated(const rosbag::MessageInstance& m, std::size_t k, const BagError& error) {
  typename Message::ConstPtr message;
  try {
    message = m.instantiate<Message>();
  } catch (const MessageArrayTooLarge& e) {
    error.fail(m.getTopic(), k, e.what());
  }
  if (!message) error.fail(m.getTopic(), k, std::string("cannot be read as ") + ros::message_traits::datatype<Message>());
  return message;
}

template <typename Message>
void collect(const rosbag::MessageInstance& m, Stream<Message>& stream, const BagError& error) {
  stream.push_back(Received<Message>{m.getTime(), instantiated<Message>(m, stream.size(), error)});
}

template <typename Message>
void sort_by_stamp(Stream<Message>& stream) {
  std::stable_sort(stream.begin(), stream.end(),
                   [](const auto& a, const auto& b) { return a.message->header.stamp < b.message->header.stamp; });
}

// Counts the decompressed bytes of the messages the import reads (as the bag records them, before each
// is deserialised) and of those it holds, each against its limit (docs/rosbag.md, "Import").
class ReadBudget {
public:
  ReadBudget(const ImportOptions& options, const BagError& error) : options_(options), error_(error) {}
  void read(const rosbag::MessageInstance& m, bool held) {
    const std::uint64_t bytes = m.size();
    read_bytes_ += bytes;
    if (read_bytes_ > options_.max_read_bytes) {
      error_.fail("holds more than " + std::to_string(options_.max_read_bytes) + " bytes of messages on the topics it imports (" +
                  m.getTopic() + " reaches it)");
    }
    held_bytes_ += held ? bytes : 0;
    if (held_bytes_ > options_.max_held_bytes) {
      error_.fail("holds more than " + std::to_string(options_.max_held_bytes) + " bytes of messages on the topics " +
                  "the import holds in memory, all but the images (" + m.getTopic() + " reaches it)");
    }
  }

private:
  const ImportOptions& options_;
  const BagError& error_;
  std::uint64_t read_bytes_ = 0, held_bytes_ = 0;
};

BagContent read_content(const rosbag::Bag& bag, const ImportOptions& options, const BagError& error) {
  const BagTopics& t = options.topics;
  BagContent content;
  const std::vector<std::string> topics{t.dataset, t.scan, t.image, t.camera_info, t.fix, t.imu, t.velocity};
  rosbag::View view(bag, rosbag::TopicQuery(topics));
  ReadBudget budget(options, error);
  for (const rosbag::MessageInstance& m : view) {
    const std::string& topic = m.getTopic();
    budget.read(m, topic != t.image);
    if (topic == t.dataset && !content.dataset_text) {
      content.dataset_text = msg::text_of(instantiated<msg::String>(m, 0, error)->data);
    }
    if (topic == t.scan) collect(m, content.scans, error);
    if (topic == t.image) {
      const std::size_t position = content.frames.size();
      content.frames.push_back(FrameStamp{instantiated<msg::Image>(m, position, error)->header.stamp, position});
    }
    if (topic == t.camera_info) collect(m, content.camera_infos, error);
    if (topic == t.fix) collect(m, content.fixes, error);
    if (topic == t.imu) collect(m, content.imus, error);
    if (topic == t.velocity) collect(m, content.velocities, error);
  }
  sort_by_stamp(content.scans);
  std::stable_sort(content.frames.begin(), content.frames.end(),
                   [](const FrameStamp& a, const FrameStamp& b) { return a.stamp < b.stamp; });
  sort_by_stamp(content.camera_infos);
  sort_by_stamp(content.fixes);
  sort_by_stamp(content.imus);
  sort_by_stamp(content.velocities);
  return content;
}

// What fovx export-bag wrote on the dataset topic: the manifest and the epoch.
struct DatasetMessage {
  dataset::Manifest manifest;
  std::int64_t epoch_s = 0;
};

DatasetMessage dataset_message_of(const std::string& text, const std::string& topic, const BagError& error) {
  // The nesting is bounded before anything recursive: dump() below recurses once a level, and a manifest
  // nested 10^5 deep would overflow the stack; parse_located_json stops at its depth limit.
  try {
    parse_located_json(text, topic);
  } catch (const FileError& e) {
    error.fail(topic, 0, std::string("is not a ") + kBagFormat + " message: " + e.what());
  }
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || j.value("format", "") != kBagFormat || !j.contains("manifest") || !j.contains("epoch_s") ||
      !j["epoch_s"].is_number_integer()) {
    error.fail(topic, 0, std::string("is not a ") + kBagFormat + " message (format, epoch_s, manifest)");
  }
  if (j.value("format_version", 0) != kBagFormatVersion) error.fail(topic, 0, "has an unsupported format_version");
  if (!is_ros_epoch(j["epoch_s"].get<std::int64_t>())) error.fail(topic, 0, "has an epoch_s outside ROS's time range");
  return DatasetMessage{dataset::manifest_from_json_text(j["manifest"].dump(), topic), j["epoch_s"].get<std::int64_t>()};
}

std::int64_t earliest_whole_second(const BagContent& c) {
  std::optional<ros::Time> earliest;
  const auto take = [&](const auto& stream) {
    if (!stream.empty() && (!earliest || stream.front().message->header.stamp < *earliest)) {
      earliest = stream.front().message->header.stamp;
    }
  };
  take(c.scans);
  if (!c.frames.empty() && (!earliest || c.frames.front().stamp < *earliest)) earliest = c.frames.front().stamp;
  take(c.fixes);
  return earliest ? static_cast<std::int64_t>(earliest->sec) : 0;
}

// The seconds between the first two scans' stamps: the scan period of a driver that leaves scan_time 0.
double scan_period_of(const Stream<msg::LaserScan>& scans) {
  const double scan_time_s = scans.front().message->scan_time;
  if (std::isfinite(scan_time_s) && scan_time_s > 0.0) return scan_time_s;
  return scans.size() > 1 ? seconds_between(scans[1].message->header.stamp, scans[0].message->header.stamp) : 0.0;
}

// A LaserScan's angle α is our φ = −α (spec/conventions.md); a negative increment (a scanner mounted
// upside down in ROS terms) is just a positive step of φ.
dataset::LaserDescription laser_of(const Stream<msg::LaserScan>& scans, const std::string& topic, const BagError& error) {
  const msg::LaserScan& m = *scans.front().message;
  dataset::LaserDescription laser;
  laser.model = "sensor_msgs/LaserScan on " + topic + " (frame " + msg::text_of(m.header.frame_id) + ")";
  // Checked before anything is written: a message of 60 million ranges would otherwise become gigabytes
  // of scans.csv that the dataset check then refuses.
  if (m.ranges.size() > static_cast<std::size_t>(dataset::kMaxBeamCount)) {
    error.fail(
        topic, 0,
        "has " + std::to_string(m.ranges.size()) + " ranges a scan; a dataset holds at most " + std::to_string(dataset::kMaxBeamCount));
  }
  laser.beam_count = static_cast<int>(m.ranges.size());
  laser.first_beam_angle_rad = -static_cast<double>(m.angle_min);
  laser.angular_step_rad = -static_cast<double>(m.angle_increment);
  laser.beam_time_increment_s = m.time_increment;
  laser.scan_period_s = scan_period_of(scans);
  laser.min_range_m = m.range_min;
  laser.max_range_m = m.range_max;
  const auto require = [&](bool ok, const std::string& what) {
    if (!ok) error.fail(topic, 0, what);
  };
  require(laser.beam_count > 0, "has no ranges");
  require(std::abs(laser.first_beam_angle_rad) <= std::numbers::pi, "has angle_min outside [-π, π]");
  require(std::isfinite(laser.angular_step_rad) && laser.angular_step_rad != 0.0, "has angle_increment 0 or not finite");
  require(std::isfinite(laser.beam_time_increment_s) && laser.beam_time_increment_s >= 0.0, "has a negative or non-finite time_increment");
  require(laser.scan_period_s > 0.0, "has no scan_time and no second scan to take the period from");
  require(laser.min_range_m >= 0.0 && laser.max_range_m > laser.min_range_m && std::isfinite(laser.max_range_m),
          "needs 0 <= range_min < range_max, finite");
  return laser;
}

// The bag's float is the rounding of the manifest's double when fovx wrote both: take the double.
double unrounded(double from_manifest, float in_message) {
  return static_cast<float>(from_manifest) == in_message ? from_manifest : static_cast<double>(in_message);
}

dataset::LaserScan scan_of(const msg::LaserScan& m, const dataset::LaserDescription& laser, std::int64_t epoch_s, ImportSummary& summary) {
  dataset::LaserScan s;
  s.t_start_s = dataset_time_of(m.header.stamp, epoch_s);
  s.beam_dt_s = unrounded(laser.beam_time_increment_s, m.time_increment);
  for (const float r : m.ranges) {
    const bool outside = std::isfinite(r) && (r < m.range_min || r > m.range_max);
    summary.readings_outside_limits += outside ? 1 : 0;
    s.ranges_m.push_back(outside ? std::nan("") : static_cast<double>(r));
  }
  for (std::size_t i = 0; i < m.ranges.size(); ++i) {
    const double value = i < m.intensities.size() ? m.intensities[i] : 0.0;
    const bool usable = std::isfinite(value) && value >= 0.0;
    summary.intensities_replaced += usable || m.intensities.empty() ? 0 : 1;
    s.intensities.push_back(usable ? value : 0.0);
  }
  return s;
}

void check_scan_geometry(const msg::LaserScan& m, const msg::LaserScan& first, const dataset::LaserDescription& laser, std::size_t k,
                         const std::string& topic, const BagError& error) {
  if (static_cast<int>(m.ranges.size()) != laser.beam_count) {
    error.fail(topic, k,
               "has " + std::to_string(m.ranges.size()) + " ranges; the laser has " + std::to_string(laser.beam_count) + " beams");
  }
  if (!m.intensities.empty() && m.intensities.size() != m.ranges.size()) {
    error.fail(topic, k, "has " + std::to_string(m.intensities.size()) + " intensities for " + std::to_string(m.ranges.size()) + " ranges");
  }
  if (m.angle_min != first.angle_min || m.angle_increment != first.angle_increment) {
    error.fail(topic, k, "changes angle_min or angle_increment; a dataset has one laser geometry");
  }
}

Camera camera_of(const msg::CameraInfo& m, const std::string& topic, const BagError& error) {
  const bool no_distortion = m.D.empty() || std::all_of(m.D.begin(), m.D.end(), [](double d) { return d == 0.0; });
  if (!no_distortion && (m.distortion_model != "plumb_bob" || m.D.size() != 5)) {
    error.fail(topic, 0,
               "has distortion model '" + msg::text_of(m.distortion_model) + "' with " + std::to_string(m.D.size()) +
                   " coefficients; fovx's camera takes plumb_bob (k1, k2, p1, p2, k3)");
  }
  if (m.K[1] != 0.0) error.fail(topic, 0, "has a skewed K (K[1] = " + format_number(m.K[1], 6) + "); the dataset format has no skew");
  const auto finite = [](double v) { return std::isfinite(v); };
  if (m.width == 0 || m.height == 0 || m.width > dataset::kMaxImageSide || m.height > dataset::kMaxImageSide) {
    error.fail(topic, 0, "has an image size of " + std::to_string(m.width) + "×" + std::to_string(m.height) + " px");
  }
  if (!(m.K[0] > 0.0) || !(m.K[4] > 0.0) || !std::all_of(m.K.begin(), m.K.end(), finite) || !std::all_of(m.D.begin(), m.D.end(), finite)) {
    error.fail(topic, 0, "needs finite K and D with fx, fy > 0");
  }
  Camera c;
  c.width_px = static_cast<int>(m.width);
  c.height_px = static_cast<int>(m.height);
  c.fx_px = m.K[0];
  c.cx_px = m.K[2];
  c.fy_px = m.K[4];
  c.cy_px = m.K[5];
  c.skew_px = 0.0;
  if (!no_distortion) c.distortion = OpenCvDistortion{m.D[0], m.D[1], m.D[2], m.D[3], m.D[4]};
  return c;
}

// The image as 8-bit grey: mono8 as it is, colour converted with OpenCV's luma weights.
cv::Mat grey_image_of(const msg::Image& m, const Camera& camera, std::size_t k, const std::string& topic, const BagError& error) {
  static const std::map<std::string, std::pair<int, int>> kColour{{enc::MONO8, {1, -1}},
                                                                  {enc::RGB8, {3, cv::COLOR_RGB2GRAY}},
                                                                  {enc::BGR8, {3, cv::COLOR_BGR2GRAY}},
                                                                  {enc::RGBA8, {4, cv::COLOR_RGBA2GRAY}},
                                                                  {enc::BGRA8, {4, cv::COLOR_BGRA2GRAY}}};
  const std::string encoding = msg::text_of(m.encoding);
  const auto it = kColour.find(encoding);
  if (it == kColour.end()) {
    error.fail(topic, k, "has encoding '" + encoding + "'; fovx takes mono8, rgb8, bgr8, rgba8 and bgra8");
  }
  if (static_cast<int>(m.width) != camera.width_px || static_cast<int>(m.height) != camera.height_px) {
    error.fail(topic, k,
               "is " + std::to_string(m.width) + "×" + std::to_string(m.height) + " px; the camera is " + std::to_string(camera.width_px) +
                   "×" + std::to_string(camera.height_px));
  }
  const auto channels = static_cast<std::size_t>(it->second.first);
  if (m.step < m.width * channels || m.data.size() < static_cast<std::size_t>(m.step) * m.height) {
    error.fail(topic, k, "holds " + std::to_string(m.data.size()) + " bytes, fewer than its step and height need");
  }
  const cv::Mat view(static_cast<int>(m.height), static_cast<int>(m.width), CV_8UC(static_cast<int>(channels)),
                     const_cast<std::uint8_t*>(m.data.data()), m.step);
  cv::Mat grey;
  if (it->second.second < 0) {
    grey = view.clone();
  } else {
    cv::cvtColor(view, grey, it->second.second);
  }
  return grey;
}

// The latest message of stream stamped at or before t, no older than window_s.
template <typename Message>
const Message* latest_before(const Stream<Message>& stream, const ros::Time& t, double window_s) {
  const auto after =
      std::upper_bound(stream.begin(), stream.end(), t, [](const ros::Time& v, const auto& r) { return v < r.message->header.stamp; });
  if (after == stream.begin()) return nullptr;
  const Message& m = *std::prev(after)->message;
  return seconds_between(t, m.header.stamp) <= window_s ? &m : nullptr;
}

Vec3 vec3_of(const msg::Vector3& v) { return Vec3(v.x, v.y, v.z); }

std::vector<dataset::NavigationRecord> navigation_of(const BagContent& c, const ImportOptions& options, std::int64_t epoch_s,
                                                     ImportSummary& summary, const BagError& error) {
  std::vector<dataset::NavigationRecord> records;
  for (std::size_t k = 0; k < c.fixes.size(); ++k) {
    const msg::NavSatFix& fix = *c.fixes[k].message;
    if (fix.status.status < msg::NavSatStatus::STATUS_FIX) {
      ++summary.fixes_without_solution;
      continue;
    }
    const msg::Imu* imu = latest_before(c.imus, fix.header.stamp, options.pairing_window_s);
    const msg::TwistStamped* velocity = latest_before(c.velocities, fix.header.stamp, options.pairing_window_s);
    if (!imu || !velocity) {
      ++summary.fixes_unpaired;
      continue;
    }
    RosNavigationState ros;
    ros.orientation = Eigen::Quaterniond(imu->orientation.w, imu->orientation.x, imu->orientation.y, imu->orientation.z);
    ros.angular_velocity_rad_s = vec3_of(imu->angular_velocity);
    ros.linear_acceleration_m_s2 = vec3_of(imu->linear_acceleration);
    ros.velocity_enu_m_s = vec3_of(velocity->twist.linear);
    dataset::NavigationRecord r;
    r.position = Geodetic{fix.latitude, fix.longitude, fix.altitude};
    const double t_valid_s = dataset_time_of(fix.header.stamp, epoch_s);
    try {
      r.solution = solution_from_ros_navigation(ros, t_valid_s, Vec3::Zero());
    } catch (const InvalidArgument& e) {
      error.fail(options.topics.fix, k, std::string("its Imu and TwistStamped give no navigation solution: ") + e.what());
    }
    r.t_publish_s = dataset_time_of(c.fixes[k].bag_time, epoch_s);
    if (r.t_publish_s < t_valid_s) {
      r.t_publish_s = t_valid_s;
      ++summary.publications_before_validity;
    }
    records.push_back(r);
  }
  return records;
}

dataset::Manifest foreign_manifest(const BagContent& c, const fs::path& bag_file, const BagTopics& topics,
                                   const std::vector<dataset::NavigationRecord>& navigation, const BagError& error) {
  if (c.camera_infos.empty()) error.fail("has no message on " + topics.camera_info + " (sensor_msgs/CameraInfo)");
  if (navigation.empty()) error.fail("has no usable navigation solution on " + topics.fix);
  dataset::Manifest m;
  m.name = bag_file.stem().string();
  m.description = "imported from " + bag_file.filename().string() + " by fovx import-bag; mounting unknown (identity)";
  m.laser = laser_of(c.scans, topics.scan, error);
  m.camera_model = "sensor_msgs/CameraInfo on " + topics.camera_info;
  m.camera = camera_of(*c.camera_infos.front().message, topics.camera_info, error);
  m.origin = navigation.front().position;
  return m;
}

dataset::Dataset dataset_of(const BagContent& c, const dataset::Manifest& manifest, const ImportOptions& options, std::int64_t epoch_s,
                            ImportSummary& summary, const BagError& error) {
  dataset::Dataset data;
  data.manifest = manifest;
  for (std::size_t k = 0; k < c.scans.size(); ++k) {
    const msg::LaserScan& m = *c.scans[k].message;
    check_scan_geometry(m, *c.scans.front().message, manifest.laser, k, options.topics.scan, error);
    data.scans.push_back(scan_of(m, manifest.laser, epoch_s, summary));
    data.scans.back().index = static_cast<int>(k);
  }
  for (std::size_t k = 0; k < c.frames.size(); ++k) {
    data.frames.push_back(dataset::CameraFrame{static_cast<int>(k), dataset_time_of(c.frames[k].stamp, epoch_s), {}});
  }
  return data;
}

// The second pass: each image of the topic read again in the bag's order, converted and written under
// its number in stamp order, so that one frame at a time is held.
void write_frames(const rosbag::Bag& bag, const fs::path& staging, const BagContent& c, const Camera& camera, const ImportOptions& options,
                  const BagError& error, const BagProgress& progress) {
  std::vector<std::size_t> number_of(c.frames.size());
  for (std::size_t k = 0; k < c.frames.size(); ++k) number_of[c.frames[k].bag_position] = k;
  rosbag::View view(bag, rosbag::TopicQuery(options.topics.image));
  std::size_t position = 0;
  for (const rosbag::MessageInstance& m : view) {
    if (position == number_of.size()) error.fail(options.topics.image + " holds more messages than when it was first read");
    const std::size_t k = number_of[position++];
    const cv::Mat grey = grey_image_of(*instantiated<msg::Image>(m, k, error), camera, k, options.topics.image, error);
    const fs::path file = staging / "camera" / dataset::frame_image_name(static_cast<int>(k));
    if (!cv::imwrite(file.string(), grey)) throw FileError(file, 0, "", "cannot be written");
    if (progress) progress("camera frames", static_cast<long long>(position), static_cast<long long>(number_of.size()));
  }
}

}  // namespace

std::vector<TopicListing> bag_topics(const fs::path& bag_file) {
  rosbag::Bag bag;
  open_bag(bag, bag_file);
  return read_translating(bag_file, [&] {
    std::vector<TopicListing> topics;
    for (const auto& [topic, type] : topic_types(bag)) {
      rosbag::View view(bag, rosbag::TopicQuery(topic));
      topics.push_back(TopicListing{topic, type, view.size()});
    }
    return topics;
  });
}

// The dataset is checked where it is staged, before it takes the old one's place: a bag whose data fail
// the dataset check writes nothing, as docs/rosbag.md says, and leaves a good dataset in place. The
// problems name the files as they would have been named in directory.
void refuse_failing_check(const fs::path& staging, const fs::path& directory, const BagError& error) {
  dataset::DatasetReport report;
  dataset::read_dataset(staging, report, dataset::ReadOptions{true, {}});
  if (report.ok()) return;
  std::string first = report.problems.front();
  const std::string staged = staging.string();
  for (std::size_t at = first.find(staged); at != std::string::npos; at = first.find(staged, at)) {
    first.replace(at, staged.size(), directory.string());
    at += directory.string().size();
  }
  error.fail("gives a dataset that fails the dataset check, so nothing was written (" + std::to_string(report.problems.size()) +
             " problem(s); the first: " + first + ")");
}

ImportSummary import_bag(const fs::path& bag_file, const fs::path& directory, const ImportOptions& options, const BagProgress& progress) {
  require_non_negative(options.pairing_window_s, "pairing_window_s");
  if (dataset::lies_in_dataset_part(bag_file, directory)) {
    throw FileError(
        bag_file, 0, "",
        "lies inside a part of the dataset " + directory.string() + " that the import would replace; move the bag out, or write elsewhere");
  }
  if (options.epoch_s) require_ros_epoch(*options.epoch_s);
  rosbag::Bag bag;
  open_bag(bag, bag_file);
  const BagError error(bag_file);
  const BagTopics& t = options.topics;
  const auto types = read_translating(bag_file, [&] { return topic_types(bag); });
  require_topic(types, t.scan, "sensor_msgs/LaserScan", "--scan-topic", error);
  require_topic(types, t.image, "sensor_msgs/Image", "--image-topic", error);
  require_topic(types, t.fix, "sensor_msgs/NavSatFix", "--fix-topic", error);
  require_topic(types, t.imu, "sensor_msgs/Imu", "--imu-topic", error);
  require_topic(types, t.velocity, "geometry_msgs/TwistStamped", "--velocity-topic", error);
  const BagContent content = read_translating(bag_file, [&] { return read_content(bag, options, error); });
  if (content.scans.empty()) error.fail("has no message on " + t.scan);

  ImportSummary summary;
  std::optional<DatasetMessage> carried;
  if (content.dataset_text) carried = dataset_message_of(*content.dataset_text, t.dataset, error);
  summary.manifest_from_bag = carried.has_value();
  summary.epoch_s = options.epoch_s ? *options.epoch_s : carried ? carried->epoch_s : earliest_whole_second(content);
  const std::vector<dataset::NavigationRecord> navigation = navigation_of(content, options, summary.epoch_s, summary, error);
  const dataset::Manifest manifest = carried ? carried->manifest : foreign_manifest(content, bag_file, t, navigation, error);
  dataset::Dataset data = dataset_of(content, manifest, options, summary.epoch_s, summary, error);
  data.navigation = navigation;
  dataset::write_dataset_directory(directory, [&](const fs::path& staging) {
    dataset::write_dataset_tables(staging, data);
    read_translating(bag_file, [&] { write_frames(bag, staging, content, data.manifest.camera, options, error, progress); });
    refuse_failing_check(staging, directory, error);
  });
  summary.scans = static_cast<int>(data.scans.size());
  summary.frames = static_cast<int>(data.frames.size());
  summary.navigation = static_cast<int>(data.navigation.size());
  return summary;
}

}  // namespace fovx::rosbag_io
