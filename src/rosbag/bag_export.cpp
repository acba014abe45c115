#include "fovx/rosbag/bag_export.hpp"

#include <ros/exception.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/image_encodings.h>
#include <algorithm>
#include <opencv2/imgcodecs.hpp>

#include "fovx/core/atomic_file.hpp"
#include "fovx/core/file_error.hpp"
#include "fovx/dataset/dataset_writer.hpp"
#include "fovx/geometry/ros_frames.hpp"
#include "fovx/rosbag/bag_file_check.hpp"
#include "fovx/rosbag/bag_time.hpp"
#include "fovx/rosbag/ros_messages.hpp"

namespace fovx::rosbag_io {
namespace {

namespace fs = std::filesystem;

msg::Header header_at(const ros::Time& stamp, const char* frame_id) {
  msg::Header h;
  h.stamp = stamp;
  h.frame_id = frame_id;
  return h;
}

// A LaserScan's angle α is our φ = −α (spec/conventions.md, "ROS frames").
msg::LaserScan scan_message(const dataset::LaserScan& s, const dataset::LaserDescription& laser, const ros::Time& stamp) {
  msg::LaserScan m;
  m.header = header_at(stamp, frame_ids::laser);
  m.angle_min = static_cast<float>(-laser.first_beam_angle_rad);
  m.angle_increment = static_cast<float>(-laser.angular_step_rad);
  m.angle_max = static_cast<float>(-(laser.first_beam_angle_rad + (laser.beam_count - 1) * laser.angular_step_rad));
  m.time_increment = static_cast<float>(s.beam_dt_s);
  m.scan_time = static_cast<float>(laser.scan_period_s);
  m.range_min = static_cast<float>(laser.min_range_m);
  m.range_max = static_cast<float>(laser.max_range_m);
  m.ranges.assign(s.ranges_m.begin(), s.ranges_m.end());
  m.intensities.assign(s.intensities.begin(), s.intensities.end());
  return m;
}

msg::CameraInfo camera_info_message(const Camera& c, const ros::Time& stamp) {
  msg::CameraInfo m;
  m.header = header_at(stamp, frame_ids::camera);
  m.width = static_cast<std::uint32_t>(c.width_px);
  m.height = static_cast<std::uint32_t>(c.height_px);
  m.distortion_model = "plumb_bob";
  m.D = {c.distortion.k1, c.distortion.k2, c.distortion.p1, c.distortion.p2, c.distortion.k3};
  m.K = {c.fx_px, 0.0, c.cx_px, 0.0, c.fy_px, c.cy_px, 0.0, 0.0, 1.0};
  m.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  m.P = {c.fx_px, 0.0, c.cx_px, 0.0, 0.0, c.fy_px, c.cy_px, 0.0, 0.0, 0.0, 1.0, 0.0};
  return m;
}

msg::Image image_message(const dataset::CameraFrame& f, const ros::Time& stamp) {
  const cv::Mat image = cv::imread(f.image.string(), cv::IMREAD_UNCHANGED);
  if (image.empty() || image.type() != CV_8UC1) throw FileError(f.image, 0, "", "is not an 8-bit grey image");
  msg::Image m;
  m.header = header_at(stamp, frame_ids::camera);
  m.width = static_cast<std::uint32_t>(image.cols);
  m.height = static_cast<std::uint32_t>(image.rows);
  m.encoding = sensor_msgs::image_encodings::MONO8.c_str();
  m.step = m.width;
  m.data.resize(static_cast<std::size_t>(image.cols) * static_cast<std::size_t>(image.rows));
  for (int row = 0; row < image.rows; ++row) {
    std::copy_n(image.ptr<std::uint8_t>(row), image.cols, m.data.data() + static_cast<std::size_t>(row) * m.step);
  }
  return m;
}

msg::Vector3 vector_message(const Vec3& v) {
  msg::Vector3 m;
  m.x = v.x();
  m.y = v.y();
  m.z = v.z();
  return m;
}

// The covariances stay zero: "unknown" in sensor_msgs/Imu and NavSatFix.
void write_navigation(rosbag::Bag& bag, const dataset::NavigationRecord& r, const ExportOptions& options) {
  const ros::Time stamp = ros_time_of(r.solution.t_nav_s, options.epoch_s);
  const ros::Time published = ros_time_of(r.t_publish_s, options.epoch_s);
  const RosNavigationState ros = ros_navigation_from_solution(r.solution);
  msg::NavSatFix fix;
  fix.header = header_at(stamp, frame_ids::body);
  fix.status.status = msg::NavSatStatus::STATUS_FIX;
  fix.status.service = msg::NavSatStatus::SERVICE_GPS;
  fix.latitude = r.position.lat_deg;
  fix.longitude = r.position.lon_deg;
  fix.altitude = r.position.h_m;
  fix.position_covariance_type = msg::NavSatFix::COVARIANCE_TYPE_UNKNOWN;
  bag.write(options.topics.fix, published, fix);
  msg::Imu imu;
  imu.header = header_at(stamp, frame_ids::body);
  imu.orientation.w = ros.orientation.w();
  imu.orientation.x = ros.orientation.x();
  imu.orientation.y = ros.orientation.y();
  imu.orientation.z = ros.orientation.z();
  imu.angular_velocity = vector_message(ros.angular_velocity_rad_s);
  imu.linear_acceleration = vector_message(ros.linear_acceleration_m_s2);
  bag.write(options.topics.imu, published, imu);
  msg::TwistStamped velocity;
  velocity.header = header_at(stamp, frame_ids::world);
  velocity.twist.linear = vector_message(ros.velocity_enu_m_s);
  bag.write(options.topics.velocity, published, velocity);
}

msg::String dataset_message(const dataset::Manifest& manifest, std::int64_t epoch_s) {
  dataset::Manifest without_truth = manifest;
  without_truth.has_truth = false;  // the bag carries no truth/
  nlohmann::ordered_json j;
  j["format"] = kBagFormat;
  j["format_version"] = kBagFormatVersion;
  j["epoch_s"] = epoch_s;
  j["manifest"] = dataset::manifest_json(without_truth);
  msg::String m;
  m.data = j.dump().c_str();
  return m;
}

double earliest_time_s(const dataset::Dataset& data) {
  double t = 0.0;
  bool any = false;
  const auto take = [&](double v) {
    t = any ? std::min(t, v) : v;
    any = true;
  };
  for (const auto& s : data.scans) take(s.t_start_s);
  for (const auto& f : data.frames) take(f.t_exposure_s);
  for (const auto& n : data.navigation) take(n.solution.t_nav_s);
  return t;
}

void report(const BagProgress& progress, const char* stage, int done, std::size_t total) {
  if (progress) progress(stage, done, static_cast<long long>(total));
}

void write_messages(rosbag::Bag& bag, const dataset::Dataset& data, const ExportOptions& options, ExportSummary& summary,
                    const BagProgress& progress) {
  const BagTopics& topics = options.topics;
  bag.write(topics.dataset, ros_time_of(earliest_time_s(data), options.epoch_s), dataset_message(data.manifest, options.epoch_s));
  for (const dataset::LaserScan& s : data.scans) {
    const ros::Time stamp = ros_time_of(s.t_start_s, options.epoch_s);
    bag.write(topics.scan, stamp, scan_message(s, data.manifest.laser, stamp));
    report(progress, "scans", ++summary.scans, data.scans.size());
  }
  for (const dataset::CameraFrame& f : data.frames) {
    const ros::Time stamp = ros_time_of(f.t_exposure_s, options.epoch_s);
    bag.write(topics.camera_info, stamp, camera_info_message(data.manifest.camera, stamp));
    bag.write(topics.image, stamp, image_message(f, stamp));
    report(progress, "camera frames", ++summary.frames, data.frames.size());
  }
  for (const dataset::NavigationRecord& r : data.navigation) {
    write_navigation(bag, r, options);
    report(progress, "navigation solutions", ++summary.navigation, data.navigation.size());
  }
}

// A bag is replaced only if fovx export-bag wrote it (it records the dataset's manifest on the dataset
// topic), never a bag of the user's of the same name. The structure is checked
// first, since rosbag_storage trusts a file's lengths.
void require_replaceable_bag(const fs::path& bag_file, const std::string& dataset_topic) {
  require_replaceable_file(bag_file);
  if (!fs::exists(bag_file)) return;
  bool exported = false;
  try {
    check_bag_structure(bag_file);
    rosbag::Bag bag(bag_file.string(), rosbag::bagmode::Read);
    exported = rosbag::View(bag, rosbag::TopicQuery(dataset_topic)).size() > 0;
  } catch (const ros::Exception&) {
  } catch (const FileError&) {
  }
  if (!exported) {
    throw FileError(bag_file, 0, "",
                    "exists and is not a bag fovx export-bag wrote (nothing on " + dataset_topic +
                        "); fovx does not replace it: remove it, or give another -o");
  }
}

}  // namespace

ExportSummary export_bag(const dataset::Dataset& data, const fs::path& bag_file, const ExportOptions& options,
                         const BagProgress& progress) {
  const fs::path directory = bag_file.parent_path().empty() ? fs::path(".") : bag_file.parent_path();
  if (!fs::is_directory(directory)) throw FileError(bag_file, 0, "", "cannot be written: its directory does not exist");
  silence_rosbag_console();
  require_replaceable_bag(bag_file, options.topics.dataset);
  const fs::path partial = created_partial_file(bag_file);
  ExportSummary summary;
  try {
    rosbag::Bag bag(partial.string(), rosbag::bagmode::Write);
    write_messages(bag, data, options, summary, progress);
    bag.close();
    fs::rename(partial, bag_file);
  } catch (const ros::Exception& e) {
    fs::remove(partial);
    throw FileError(bag_file, 0, "", std::string("cannot be written (rosbag: ") + e.what() + ")");
  } catch (...) {
    fs::remove(partial);
    throw;
  }
  return summary;
}

}  // namespace fovx::rosbag_io
