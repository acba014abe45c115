// fovx's ROS1 bags (docs/rosbag.md): a dataset exported and imported again equals itself to the precision
// of the ROS messages, a second round trip changes nothing, a bag from elsewhere is read with ROS's
// conventions, and what cannot be imported is named with bag, topic and message.
#include <catch2/catch.hpp>

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "fovx/core/file_error.hpp"
#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/rosbag/bag_export.hpp"
#include "fovx/rosbag/bag_file_check.hpp"
#include "fovx/rosbag/bag_import.hpp"
#include "fovx/rosbag/bag_time.hpp"
#include "fovx/rosbag/ros_messages.hpp"
#include "fovx/sim/simulation.hpp"
#include "support/temp_files.hpp"

namespace {

namespace fs = std::filesystem;
using namespace fovx;
namespace msg = fovx::rosbag_io::msg;
using test::bytes_of;
using test::TempDir;

dataset::Dataset read_checked(const fs::path& dir) {
  dataset::DatasetReport report;
  dataset::Dataset data = dataset::read_dataset(dir, report, {true, {}});
  INFO((report.problems.empty() ? "" : report.problems.front()));
  REQUIRE(report.ok());
  return data;
}

// A short meadow: a few scans, frames and navigation solutions with their true ranges and noise.
dataset::Dataset short_meadow(const fs::path& dir) {
  sim::SimulationOptions options;
  options.max_scans = 12;
  const auto scenario = sim::load_scenario(fs::path(FOVX_SOURCE_DIR) / "fixtures" / "scenarios" / "meadow-short.json");
  sim::simulate_dataset(sim::prepared_scenario(scenario, options), options, dir);
  return read_checked(dir);
}

// The dataset's file holds the float's value printed with 7 significant digits, and those give the
// original decimal back (docs/rosbag.md): the value read is the original's.
bool same_reading(double imported, double original) { return std::isnan(original) ? std::isnan(imported) : imported == original; }

std::string failure_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a dataset exported to a bag and imported again equals it to the precision of the ROS messages", "[rosbag][analytic]") {
  const TempDir dir("fovx_bag_test_round_trip");
  const dataset::Dataset original = short_meadow(dir.path / "original");
  REQUIRE(original.scans.size() == 12);
  REQUIRE_FALSE(original.frames.empty());
  rosbag_io::export_bag(original, dir.path / "a.bag", {});
  const auto summary = rosbag_io::import_bag(dir.path / "a.bag", dir.path / "imported", {});
  CHECK(summary.manifest_from_bag);
  CHECK(summary.epoch_s == 1'000'000'000);
  CHECK(summary.readings_outside_limits == 0);
  const dataset::Dataset imported = read_checked(dir.path / "imported");

  // The manifest travels whole on the dataset topic; the truth stays behind.
  CHECK(imported.manifest.name == original.manifest.name);
  CHECK(imported.manifest.laser.first_beam_angle_rad == original.manifest.laser.first_beam_angle_rad);
  CHECK(imported.manifest.laser.angular_step_rad == original.manifest.laser.angular_step_rad);
  CHECK(imported.manifest.camera.fx_px == original.manifest.camera.fx_px);
  CHECK(imported.manifest.camera.distortion.k1 == original.manifest.camera.distortion.k1);
  CHECK(imported.manifest.T_c_from_l == original.manifest.T_c_from_l);
  CHECK(imported.manifest.T_b_from_c == original.manifest.T_b_from_c);
  CHECK(imported.manifest.origin.lat_deg == original.manifest.origin.lat_deg);
  CHECK_FALSE(imported.manifest.has_truth);

  // Times to the nanosecond (ROS time); ranges and intensities went through float32 (LaserScan).
  REQUIRE(imported.scans.size() == original.scans.size());
  for (std::size_t k = 0; k < original.scans.size(); ++k) {
    const auto &a = imported.scans[k], &b = original.scans[k];
    CHECK(std::abs(a.t_start_s - b.t_start_s) <= 0.5e-9);
    CHECK(a.beam_dt_s == b.beam_dt_s);
    REQUIRE(a.ranges_m.size() == b.ranges_m.size());
    for (std::size_t i = 0; i < b.ranges_m.size(); ++i) {
      if (!same_reading(a.ranges_m[i], b.ranges_m[i]))
        FAIL("scan " << k << " beam " << i << ": " << a.ranges_m[i] << " against " << b.ranges_m[i]);
      if (!same_reading(a.intensities[i], b.intensities[i])) FAIL("scan " << k << " intensity " << i);
    }
  }
  // Seven significant digits survive float32 for every range in [1e-3 m, 8.3e6 m) (docs/rosbag.md), so
  // the scans' file is byte for byte the original when the times are whole nanoseconds, as the
  // simulated scans' are (40 Hz). The camera's 30 Hz exposures are not: they come back to 0.5 ns.
  CHECK(bytes_of(dir.path / "imported" / dataset::files::scans) == bytes_of(dir.path / "original" / dataset::files::scans));
  // The navigation's round-trip errors (about 1e-15) lie far below half of its last printed digit.
  CHECK(bytes_of(dir.path / "imported" / dataset::files::navigation) == bytes_of(dir.path / "original" / dataset::files::navigation));

  REQUIRE(imported.frames.size() == original.frames.size());
  for (std::size_t k = 0; k < original.frames.size(); ++k) {
    CHECK(std::abs(imported.frames[k].t_exposure_s - original.frames[k].t_exposure_s) <= 0.5e-9);
    const cv::Mat a = cv::imread(imported.frames[k].image.string(), cv::IMREAD_UNCHANGED);
    const cv::Mat b = cv::imread(original.frames[k].image.string(), cv::IMREAD_UNCHANGED);
    CHECK(cv::countNonZero(a != b) == 0);
  }

  // Attitude through a quaternion, Euler rates through body rates, acceleration through specific force:
  // equal up to rounding.
  REQUIRE(imported.navigation.size() == original.navigation.size());
  for (std::size_t k = 0; k < original.navigation.size(); ++k) {
    const auto &a = imported.navigation[k], &b = original.navigation[k];
    CHECK(std::abs(a.solution.t_nav_s - b.solution.t_nav_s) <= 0.5e-9);
    CHECK(std::abs(a.t_publish_s - b.t_publish_s) <= 0.5e-9);
    CHECK(a.position.lat_deg == b.position.lat_deg);
    CHECK(a.position.h_m == b.position.h_m);
    CHECK(std::abs(a.solution.euler.psi_rad - b.solution.euler.psi_rad) < 1e-12);
    CHECK(std::abs(a.solution.euler.theta_rad - b.solution.euler.theta_rad) < 1e-12);
    CHECK(std::abs(a.solution.euler.phi_rad - b.solution.euler.phi_rad) < 1e-12);
    CHECK(std::abs(a.solution.euler_rates.psi_rad_s - b.solution.euler_rates.psi_rad_s) < 1e-12);
    CHECK((a.solution.v_o_b_m_s - b.solution.v_o_b_m_s).norm() < 1e-12);
    CHECK((a.solution.a_o_b_m_s2 - b.solution.a_o_b_m_s2).norm() < 1e-12);
  }
}

TEST_CASE("a second round trip through a bag changes no byte of the dataset", "[rosbag][analytic]") {
  const TempDir dir("fovx_bag_test_second_trip");
  const dataset::Dataset original = short_meadow(dir.path / "original");
  rosbag_io::export_bag(original, dir.path / "a.bag", {});
  rosbag_io::import_bag(dir.path / "a.bag", dir.path / "first", {});
  rosbag_io::export_bag(read_checked(dir.path / "first"), dir.path / "b.bag", {});
  rosbag_io::import_bag(dir.path / "b.bag", dir.path / "second", {});
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir.path / "first")) {
    if (!entry.is_regular_file()) continue;
    const fs::path relative = fs::relative(entry.path(), dir.path / "first");
    INFO(relative.string());
    CHECK(bytes_of(entry.path()) == bytes_of(dir.path / "second" / relative));
    ++files;
  }
  CHECK(files == 5 + original.frames.size());  // manifest, navigation, scans, frames, .fovx-result.json, images
}

namespace {

msg::Header header_at(double t_s, const char* frame) {
  msg::Header h;
  h.stamp = ros::Time(t_s);
  h.frame_id = frame;
  return h;
}

// A bag as a ROS system records it: no dataset topic, a scanner whose angles increase (φ decreases),
// a colour camera, an IMU faster than the fix.
struct ForeignBag {
  msg::LaserScan scan;
  msg::Image image;
  msg::CameraInfo info;
  std::string image_topic = "/camera/image_raw";
  std::vector<double> scan_times_s{100.0};
  std::vector<double> image_times_s{100.01};  ///< in the bag's order; image k's first byte is 255 − k
  std::vector<double> fix_times_s{100.0, 100.1, 100.2};
  double fix_without_solution_s = 100.2;

  ForeignBag() {
    scan.header = header_at(100.0, "laser");
    scan.angle_min = -1.0f;
    scan.angle_increment = 0.5f;
    scan.angle_max = 1.0f;
    scan.time_increment = 0.001f;
    scan.scan_time = 0.025f;
    scan.range_min = 0.1f;
    scan.range_max = 30.0f;
    scan.ranges = {1.5f, 0.0f, 50.0f, std::numeric_limits<float>::infinity(), std::nanf("")};
    image.header = header_at(100.01, "camera");
    image.width = 2;
    image.height = 1;
    image.encoding = "rgb8";
    image.step = 6;
    image.data = {255, 0, 0, 0, 0, 255};
    info.header = image.header;
    info.width = 2;
    info.height = 1;
    info.distortion_model = "plumb_bob";
    info.D = {0.1, -0.2, 0.001, 0.002, 0.03};
    info.K = {500.0, 0.0, 0.5, 0.0, 510.0, 0.25, 0.0, 0.0, 1.0};
  }

  void write(const fs::path& file) const {
    rosbag::Bag bag(file.string(), rosbag::bagmode::Write);
    for (const double t : scan_times_s) {
      msg::LaserScan s = scan;
      s.header.stamp = ros::Time(t);
      bag.write("/scan", s.header.stamp, s);
    }
    for (std::size_t k = 0; k < image_times_s.size(); ++k) {
      msg::Image m = image;
      m.header.stamp = ros::Time(image_times_s[k]);
      if (!m.data.empty()) m.data[0] = static_cast<std::uint8_t>(255 - k);
      bag.write(image_topic, m.header.stamp, m);
    }
    bag.write("/camera/camera_info", info.header.stamp, info);
    for (const double t : {99.995, 100.0, 100.05, 100.095}) {
      msg::Imu imu;
      imu.header = header_at(t, "imu");
      imu.orientation.w = 1.0;              // base_link along ENU: heading east, level
      imu.linear_acceleration.z = 9.80665;  // at rest: the accelerometer feels the ground's push, up
      bag.write("/imu/data", imu.header.stamp, imu);
    }
    for (const double t : {100.0, 100.1}) {
      msg::TwistStamped v;
      v.header = header_at(t, "gps");
      v.twist.linear.x = 1.0;  // east
      v.twist.linear.y = 2.0;  // north
      v.twist.linear.z = 3.0;  // up
      bag.write("/vel", ros::Time(t + 0.03), v);
    }
    for (const double t : fix_times_s) {
      msg::NavSatFix fix;
      fix.header = header_at(t, "gps");
      fix.status.status = t == fix_without_solution_s ? msg::NavSatStatus::STATUS_NO_FIX : msg::NavSatStatus::STATUS_FIX;
      fix.latitude = 52.3;
      fix.longitude = 10.5;
      fix.altitude = 80.0 + t - 100.0;
      bag.write("/fix", ros::Time(t + 0.03), fix);
    }
  }
};

}  // namespace

TEST_CASE("a bag from a ROS system is read with ROS's frames, times and range semantics", "[rosbag][analytic]") {
  const TempDir dir("fovx_bag_test_foreign");
  ForeignBag().write(dir.path / "f.bag");
  const auto summary = rosbag_io::import_bag(dir.path / "f.bag", dir.path / "d", {});
  const dataset::Dataset data = read_checked(dir.path / "d");
  CHECK_FALSE(summary.manifest_from_bag);
  CHECK(summary.epoch_s == 100);  // the earliest stamp's whole second
  // α = −1 + 0.5 i is φ = 1 − 0.5 i (spec/conventions.md).
  CHECK(data.manifest.laser.first_beam_angle_rad == 1.0);
  CHECK(data.manifest.laser.angular_step_rad == -0.5);
  CHECK(data.manifest.laser.beam_count == 5);
  // REP-117: readings below range_min or above range_max are invalid; ±inf and nan stay what they are.
  CHECK(summary.readings_outside_limits == 2);
  const auto& r = data.scans.at(0).ranges_m;
  CHECK(r[0] == 1.5);
  CHECK(std::isnan(r[1]));
  CHECK(std::isnan(r[2]));
  CHECK(r[3] == std::numeric_limits<double>::infinity());
  CHECK(std::isnan(r[4]));
  CHECK(data.scans[0].intensities == std::vector<double>(5, 0.0));
  CHECK(data.scans[0].t_start_s == 0.0);
  // CameraInfo's K and plumb_bob D are our camera.
  CHECK(data.manifest.camera.fx_px == 500.0);
  CHECK(data.manifest.camera.fy_px == 510.0);
  CHECK(data.manifest.camera.cy_px == 0.25);
  CHECK(data.manifest.camera.distortion.k3 == 0.03);
  // rgb8 to grey with OpenCV's weights: 0.299·255 = 76.2 and 0.114·255 = 29.1.
  const cv::Mat grey = cv::imread(data.frames.at(0).image.string(), cv::IMREAD_UNCHANGED);
  REQUIRE(grey.type() == CV_8UC1);
  CHECK(grey.at<std::uint8_t>(0, 0) == 76);
  CHECK(grey.at<std::uint8_t>(0, 1) == 29);
  // Two fixes with a solution; the one without is skipped. Each takes the latest Imu at or before it.
  CHECK(summary.fixes_without_solution == 1);
  REQUIRE(data.navigation.size() == 2);
  const auto& nav = data.navigation[1];
  CHECK(std::abs(nav.solution.t_nav_s - 0.1) < 1e-9);
  CHECK(std::abs(nav.t_publish_s - 0.13) < 1e-9);  // the bag's time: when the fix arrived
  CHECK(nav.position.h_m == Approx(80.1).epsilon(1e-12));
  // base_link along ENU's axes is b heading east, level: Ψ = π/2.
  // (read back from navigation.csv, which prints 12 significant digits)
  CHECK(std::abs(nav.solution.euler.psi_rad - M_PI / 2) < 5e-12);
  CHECK(std::abs(nav.solution.euler.theta_rad) < 1e-15);
  CHECK(std::abs(nav.solution.euler.phi_rad) < 1e-15);
  CHECK(nav.solution.a_o_b_m_s2.norm() < 1e-14);
  CHECK(nav.solution.v_o_b_m_s == Vec3(2.0, 1.0, -3.0));
  CHECK(data.manifest.origin.lat_deg == 52.3);
}

TEST_CASE("what a bag cannot give is named with the bag, the topic and the message", "[rosbag][analytic]") {
  const TempDir dir("fovx_bag_test_errors");
  const fs::path good = dir.path / "good.bag";
  ForeignBag().write(good);

  rosbag_io::ImportOptions other_scan;
  other_scan.topics.scan = "/nope";
  const std::string missing = failure_of([&] { rosbag_io::import_bag(good, dir.path / "d1", other_scan); });
  CHECK_THAT(missing, Catch::Contains("good.bag") && Catch::Contains("no topic /nope") && Catch::Contains("--scan-topic") &&
                          Catch::Contains("/scan (sensor_msgs/LaserScan)"));

  rosbag_io::ImportOptions wrong_type;
  wrong_type.topics.scan = "/vel";
  CHECK_THAT(failure_of([&] { rosbag_io::import_bag(good, dir.path / "d2", wrong_type); }),
             Catch::Contains("/vel holds geometry_msgs/TwistStamped, not sensor_msgs/LaserScan"));

  ForeignBag mono16;
  mono16.image.encoding = "mono16";
  mono16.write(dir.path / "mono16.bag");
  CHECK_THAT(failure_of([&] { rosbag_io::import_bag(dir.path / "mono16.bag", dir.path / "d3", {}); }),
             Catch::Contains("/camera/image_raw message 0: has encoding 'mono16'"));

  ForeignBag short_image;
  short_image.image.data = {255, 0, 0, 0, 0};
  short_image.write(dir.path / "short.bag");
  CHECK_THAT(failure_of([&] { rosbag_io::import_bag(dir.path / "short.bag", dir.path / "d4", {}); }), Catch::Contains("holds 5 bytes"));

  // One range more than a dataset holds: refused from the message, before scans.csv is written.
  ForeignBag wide_scan;
  wide_scan.scan.ranges.assign(100001, 1.0f);
  wide_scan.write(dir.path / "wide.bag");
  CHECK_THAT(failure_of([&] { rosbag_io::import_bag(dir.path / "wide.bag", dir.path / "d6", {}); }),
             Catch::Contains("/scan message 0: has 100001 ranges a scan; a dataset holds at most 100000"));

  // The messages the import reads, and those it holds, counted from the sizes the bag records before
  // each is read.
  rosbag_io::ImportOptions little_work;
  little_work.max_read_bytes = 100;
  CHECK_THAT(failure_of([&] { rosbag_io::import_bag(good, dir.path / "d7", little_work); }),
             Catch::Contains("good.bag") && Catch::Contains("holds more than 100 bytes of messages on the topics it imports"));
  rosbag_io::ImportOptions small_memory;
  small_memory.max_held_bytes = 100;
  CHECK_THAT(failure_of([&] { rosbag_io::import_bag(good, dir.path / "d8", small_memory); }),
             Catch::Contains("good.bag") && Catch::Contains("holds more than 100 bytes of messages on the topics the import "
                                                            "holds in memory, all but the images"));

  const std::string bytes = bytes_of(good);
  std::ofstream(dir.path / "truncated.bag", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  CHECK_THAT(failure_of([&] { rosbag_io::import_bag(dir.path / "truncated.bag", dir.path / "d5", {}); }),
             Catch::Contains("truncated.bag") && Catch::Contains("ROS1 bag"));

  std::ofstream(dir.path / "text.bag") << "not a bag\n";
  CHECK_THAT(failure_of([&] { rosbag_io::bag_topics(dir.path / "text.bag"); }), Catch::Contains("is not a readable ROS1 bag"));
  CHECK_THAT(failure_of([&] { rosbag_io::bag_topics(dir.path / "absent.bag"); }), Catch::Contains("does not exist"));
  // Nothing was written for a bag that could not be imported.
  for (const char* d : {"d1", "d2", "d3", "d4", "d5", "d6", "d7"}) CHECK_FALSE(fs::exists(dir.path / d));
}

TEST_CASE("a bag whose lengths point past its records is refused before rosbag allocates them", "[rosbag][analytic]") {
  const TempDir dir("fovx_bag_test_structure");
  ForeignBag().write(dir.path / "good.bag");
  CHECK_NOTHROW(rosbag_io::check_bag_structure(dir.path / "good.bag"));
  const std::string good = bytes_of(dir.path / "good.bag");
  const auto spoiled = [&](std::size_t at, const std::string& bytes) {
    std::string copy = good;
    copy.replace(at, bytes.size(), bytes);
    std::ofstream(dir.path / "spoiled.bag", std::ios::binary) << copy;
    return failure_of([&] { rosbag_io::import_bag(dir.path / "spoiled.bag", dir.path / "d", {}); });
  };
  // The first record (the bag header) starts after the 13 bytes of "#ROSBAG V2.0\n" with its header's length:
  // 4 GiB there is what made rosbag_storage allocate past the fuzzer's limit.
  CHECK_THAT(spoiled(13, std::string(4, '\xff')), Catch::Contains("at byte 13: the record's header runs past its end"));
  CHECK_THAT(spoiled(0, "#ROSBAG V1.2"), Catch::Contains("does not open with"));
  // The fuzzer's input that found it (fixtures/fuzz/bag/).
  const fs::path found = fs::path(FOVX_SOURCE_DIR) / "fixtures" / "fuzz" / "bag" / "regression-oom-record-length";
  CHECK_THAT(failure_of([&] { rosbag_io::check_bag_structure(found); }), Catch::Contains("is not a readable ROS1 bag (at byte"));
  CHECK_FALSE(fs::exists(dir.path / "d"));
}

TEST_CASE("a bag whose index points between its chunk's messages is refused before rosbag parses there", "[rosbag][analytic]") {
  // The fuzzer's input (fixtures/fuzz/bag/): the index after the chunk at byte 31070 points 4121 bytes
  // into the chunk, inside a message; rosbag_storage parsed a header there and read past its buffer.
  const fs::path found = fs::path(FOVX_SOURCE_DIR) / "fixtures" / "fuzz" / "bag" / "regression-index-offset";
  CHECK_THAT(failure_of([&] { rosbag_io::check_bag_structure(found); }),
             Catch::Contains("at byte 31070: an index entry points at no message of its chunk"));
  const TempDir dir("fovx_bag_test_index");
  ForeignBag().write(dir.path / "good.bag");
  CHECK_NOTHROW(rosbag_io::check_bag_structure(dir.path / "good.bag"));
}

TEST_CASE("a bag whose connection data holds a field longer than that data is refused before rosbag parses it", "[rosbag][analytic]") {
  // The fuzzer's input (fixtures/fuzz/bag/): the first field of the connection record at byte 31734
  // claims 0x03000000-odd bytes of its 2269 bytes of data; rosbag_storage parses a connection's data as
  // a header without checking a field's length and read past its buffer (ASan: heap-buffer-overflow in
  // ros::Header::parse).
  const fs::path found = fs::path(FOVX_SOURCE_DIR) / "fixtures" / "fuzz" / "bag" / "regression-connection-field";
  CHECK_THAT(failure_of([&] { rosbag_io::check_bag_structure(found); }),
             Catch::Contains("at byte 31734: a header field runs past its header"));
  const TempDir dir("fovx_bag_test_connection");
  CHECK_THAT(failure_of([&] { rosbag_io::import_bag(found, dir.path / "d", {}); }), Catch::Contains("at byte 31734"));
  CHECK_FALSE(fs::exists(dir.path / "d"));
}

TEST_CASE("a message whose array claims more bytes than a chunk may hold is refused before ROS allocates it", "[rosbag][analytic]") {
  const TempDir dir("fovx_bag_test_arrays");
  ForeignBag().write(dir.path / "good.bag");
  const std::string good = bytes_of(dir.path / "good.bag");
  // An array on the wire is its element count (uint32, little-endian) and then its elements.
  const auto import_with_count = [&](const std::string& count_then_elements, std::uint32_t count) {
    const std::size_t at = good.find(count_then_elements);
    REQUIRE(at != std::string::npos);
    REQUIRE(good.find(count_then_elements, at + 1) == std::string::npos);
    std::string copy = good;
    for (std::size_t i = 0; i < 4; ++i) copy[at + i] = static_cast<char>((count >> (8 * i)) & 0xffu);
    std::ofstream(dir.path / "spoiled.bag", std::ios::binary) << copy;
    return failure_of([&] { rosbag_io::import_bag(dir.path / "spoiled.bag", dir.path / "d", {}); });
  };
  const std::uint32_t limit = static_cast<std::uint32_t>(rosbag_io::kMaxChunkBytes);
  // The image's step (6) and then its data: 6 bytes, red then blue.
  const std::string image_data("\x06\0\0\0\x06\0\0\0\xff\0\0\0\0\xff", 14);
  CHECK_THAT(import_with_count(image_data.substr(4), limit + 1),
             Catch::Contains("spoiled.bag") &&
                 Catch::Contains("/camera/image_raw message 0: claims an array of 268435457 × 1 bytes, more than a chunk may "
                                 "hold (268435456 bytes)"));
  // At the limit the array is allocated, and the message is too short for it.
  const std::string at_limit = import_with_count(image_data.substr(4), limit);
  CHECK_THAT(at_limit, Catch::Contains("is not a readable ROS1 bag (rosbag:") && !Catch::Contains("claims an array"));
  // The scan's ranges are floats: the limit counts bytes, not elements.
  const float first_ranges[2] = {1.5f, 0.0f};
  const std::string ranges = std::string("\x05\0\0\0", 4) + std::string(reinterpret_cast<const char*>(first_ranges), 8);
  CHECK_THAT(import_with_count(ranges, limit / 4 + 1), Catch::Contains("/scan message 0: claims an array of 67108865 × 4 bytes"));
  CHECK_FALSE(fs::exists(dir.path / "d"));
  // The fuzzer's input (fixtures/fuzz/bag/): an image whose data claims 4294964480 bytes.
  const fs::path found = fs::path(FOVX_SOURCE_DIR) / "fixtures" / "fuzz" / "bag" / "regression-oom-array-length";
  CHECK_THAT(failure_of([&] { rosbag_io::import_bag(found, dir.path / "d", {}); }),
             Catch::Contains("message") && Catch::Contains("claims an array of 4294964480 × 1 bytes"));
}

TEST_CASE("stamps more than 2^31 s apart are compared by their difference, where ROS's Time - Time throws", "[rosbag][analytic]") {
  // By hand: (2^32 - 1) s - 1 s, both ways; 101 s - 100.999999999 s.
  CHECK(rosbag_io::seconds_between(ros::Time(4294967295u, 0), ros::Time(1, 0)) == 4294967294.0);
  CHECK(rosbag_io::seconds_between(ros::Time(1, 0), ros::Time(4294967295u, 0)) == -4294967294.0);
  CHECK(rosbag_io::seconds_between(ros::Time(101, 0), ros::Time(100, 999999999)) == 1e-9);
  CHECK_THROWS_AS(ros::Time(4294967295u, 0) - ros::Time(1, 0), std::runtime_error);

  const TempDir dir("fovx_bag_test_far_stamps");
  SECTION("a fix 4·10^9 s after the latest Imu and TwistStamped is outside the pairing window: skipped and counted") {
    ForeignBag late_fix;
    late_fix.fix_times_s.push_back(4.0e9);
    late_fix.write(dir.path / "late_fix.bag");
    const auto summary = rosbag_io::import_bag(dir.path / "late_fix.bag", dir.path / "d", {});
    CHECK(summary.fixes_unpaired == 1);
    CHECK(summary.fixes_without_solution == 1);
    CHECK(summary.navigation == 2);
  }
  SECTION("a driver that leaves scan_time 0 takes the period from a second scan 4·10^9 s after the first") {
    ForeignBag late_scan;
    late_scan.scan.scan_time = 0.0f;
    late_scan.scan_times_s.push_back(4.0e9);
    late_scan.write(dir.path / "late_scan.bag");
    rosbag_io::import_bag(dir.path / "late_scan.bag", dir.path / "d", {});
    // 4·10^9 s − 100 s, which a double holds exactly.
    CHECK(read_checked(dir.path / "d").manifest.laser.scan_period_s == 3999999900.0);
  }
  SECTION("the fuzzer's input (fixtures/fuzz/bag/), a fix 2^31 s or more after its Imu, gives at most a FileError") {
    const fs::path found = fs::path(FOVX_SOURCE_DIR) / "fixtures" / "fuzz" / "bag" / "regression-duration-range";
    CHECK_NOTHROW(failure_of([&] { rosbag_io::import_bag(found, dir.path / "d", {}); }));
  }
}

// The bag in as out, but the dataset topic's text as edited.
void with_dataset_text(const fs::path& in, const fs::path& out, const std::function<std::string(const std::string&)>& edited) {
  rosbag::Bag source(in.string(), rosbag::bagmode::Read);
  rosbag::Bag target(out.string(), rosbag::bagmode::Write);
  for (const rosbag::MessageInstance& m : rosbag::View(source)) {
    if (m.getTopic() != rosbag_io::BagTopics{}.dataset) {
      target.write(m.getTopic(), m.getTime(), m);
      continue;
    }
    msg::String text = *m.instantiate<msg::String>();
    text.data = edited(msg::text_of(text.data)).c_str();
    target.write(m.getTopic(), m.getTime(), text);
  }
}

std::string with_epoch(const std::string& text, std::int64_t epoch_s) {
  nlohmann::json j = nlohmann::json::parse(text);
  j["epoch_s"] = epoch_s;
  return j.dump();
}

TEST_CASE("an epoch outside ROS's time range is refused, where a stamp's nanoseconds from it would overflow", "[rosbag][analytic]") {
  // ROS time is 0 … 2^32 − 1 s; (1 s − 9.3·10^9 s) in nanoseconds passes 2^63 and wrapped to a wrong time before.
  CHECK_THROWS_WITH(rosbag_io::dataset_time_of(ros::Time(1, 0), -9'300'000'000), Catch::Contains("argument 'epoch_s'"));
  CHECK_THROWS_WITH(rosbag_io::dataset_time_of(ros::Time(1, 0), 9'300'000'000), Catch::Contains("argument 'epoch_s'"));
  CHECK_THROWS_WITH(rosbag_io::ros_time_of(0.5, std::int64_t{1} << 40), Catch::Contains("argument 'epoch_s'"));
  CHECK(rosbag_io::dataset_time_of(ros::Time(4294967295u, 0), 0) == 4294967295.0);
  // −(2^32 − 1) s + 1 ns, which a double holds as −(2^32 − 1) s (its spacing there is 2^-20 s).
  CHECK(rosbag_io::dataset_time_of(ros::Time(0, 1), 4294967295) == -4294967295.0);

  const TempDir dir("fovx_bag_test_epochs");
  ForeignBag().write(dir.path / "foreign.bag");
  rosbag_io::ImportOptions far_epoch;
  far_epoch.epoch_s = std::int64_t{1} << 40;
  CHECK_THROWS_WITH(rosbag_io::import_bag(dir.path / "foreign.bag", dir.path / "d1", far_epoch), Catch::Contains("argument 'epoch_s'"));
  rosbag_io::ImportOptions nan_window;
  nan_window.pairing_window_s = std::nan("");
  CHECK_THROWS_WITH(rosbag_io::import_bag(dir.path / "foreign.bag", dir.path / "d2", nan_window),
                    Catch::Contains("argument 'pairing_window_s'"));

  rosbag_io::export_bag(short_meadow(dir.path / "original"), dir.path / "exported.bag", {});
  with_dataset_text(dir.path / "exported.bag", dir.path / "far.bag",
                    [](const std::string& text) { return with_epoch(text, -(std::int64_t{1} << 40)); });
  CHECK_THAT(failure_of([&] { rosbag_io::import_bag(dir.path / "far.bag", dir.path / "d3", {}); }),
             Catch::Contains("far.bag") && Catch::Contains("/fovx/dataset") && Catch::Contains("epoch_s outside ROS's time range"));
  for (const char* d : {"d1", "d2", "d3"}) CHECK_FALSE(fs::exists(dir.path / d));
}

TEST_CASE("a manifest nested 10^5 deep on the dataset topic is refused before anything recurses into it", "[rosbag][analytic]") {
  const TempDir dir("fovx_bag_test_deep");
  rosbag_io::export_bag(short_meadow(dir.path / "original"), dir.path / "exported.bag", {});
  with_dataset_text(dir.path / "exported.bag", dir.path / "deep.bag", [](const std::string& text) {
    // Valid JSON: the manifest gains a member "deep" of 10^5 nested arrays.
    const std::size_t at = text.find("\"manifest\":{") + 12;
    return text.substr(0, at) + "\"deep\":" + std::string(100000, '[') + std::string(100000, ']') + "," + text.substr(at);
  });
  CHECK_THAT(failure_of([&] { rosbag_io::import_bag(dir.path / "deep.bag", dir.path / "d", {}); }),
             Catch::Contains("deep.bag") && Catch::Contains("/fovx/dataset") && Catch::Contains("nested deeper than 64 levels"));
  CHECK_FALSE(fs::exists(dir.path / "d"));
}

TEST_CASE("a bag inside a part of the dataset it would replace, or whose data fail the check, writes nothing", "[rosbag][analytic]") {
  const TempDir dir("fovx_bag_test_replaced");
  const fs::path target = dir.path / "data";
  ForeignBag().write(dir.path / "foreign.bag");
  rosbag_io::import_bag(dir.path / "foreign.bag", target, {});
  const std::string good = bytes_of(target / "laser" / "scans.csv");

  fs::copy_file(dir.path / "foreign.bag", target / "camera" / "flight.bag");
  CHECK_THAT(failure_of([&] { rosbag_io::import_bag(target / "camera" / "flight.bag", target, {}); }),
             Catch::Contains("flight.bag") && Catch::Contains("lies inside a part of the dataset"));
  CHECK(fs::exists(target / "camera" / "flight.bag"));

  ForeignBag twice;
  twice.scan_times_s = {100.0, 100.0};
  twice.write(dir.path / "twice.bag");
  CHECK_THAT(failure_of([&] { rosbag_io::import_bag(dir.path / "twice.bag", target, {}); }),
             Catch::Contains("twice.bag") && Catch::Contains("fails the dataset check, so nothing was written") &&
                 Catch::Contains((target / "laser").string()));
  CHECK(bytes_of(target / "laser" / "scans.csv") == good);
}

// An import that held every image would take gigabytes for a small bag of compressed chunks: the frames
// are streamed, read once for their stamps and again one at a time to be written.
TEST_CASE("camera frames are streamed, not held, and numbered in stamp order whatever the bag's order", "[rosbag][analytic]") {
  const TempDir dir("fovx_bag_test_streamed");
  ForeignBag bag;
  bag.image = msg::Image{};
  bag.image.header = header_at(100.01, "camera");
  bag.image.width = bag.info.width = 1000;
  bag.image.height = bag.info.height = 1000;
  bag.info.K = {500.0, 0.0, 499.5, 0.0, 500.0, 499.5, 0.0, 0.0, 1.0};
  bag.image.encoding = "mono8";
  bag.image.step = 1000;
  bag.image.data.assign(1000 * 1000, 7);
  bag.image_times_s = {100.03, 100.01, 100.02};
  bag.write(dir.path / "frames.bag");
  // Three frames of 1 MB each, and everything else far below 1 MB: held, the images alone exceed it.
  rosbag_io::ImportOptions small_memory;
  small_memory.max_held_bytes = 1000 * 1000;
  const auto summary = rosbag_io::import_bag(dir.path / "frames.bag", dir.path / "d", small_memory);
  CHECK(summary.frames == 3);
  const dataset::Dataset data = read_checked(dir.path / "d");
  // Written second, stamped first: frame 0. Its first pixel is 255 − 1.
  const std::vector<int> first_pixels{254, 253, 255};
  for (std::size_t k = 0; k < 3; ++k) {
    const cv::Mat grey = cv::imread(data.frames.at(k).image.string(), cv::IMREAD_UNCHANGED);
    CHECK(grey.at<std::uint8_t>(0, 0) == first_pixels[k]);
    CHECK(grey.at<std::uint8_t>(999, 999) == 7);
  }
  CHECK(data.frames[0].t_exposure_s < data.frames[1].t_exposure_s);
  CHECK(data.frames[1].t_exposure_s < data.frames[2].t_exposure_s);
}

TEST_CASE("the topics of a bag are listed with their types and counts", "[rosbag][analytic]") {
  const TempDir dir("fovx_bag_test_list");
  ForeignBag().write(dir.path / "f.bag");
  std::map<std::string, std::pair<std::string, std::uint32_t>> topics;
  for (const auto& t : rosbag_io::bag_topics(dir.path / "f.bag")) topics[t.topic] = {t.type, t.messages};
  CHECK(topics.at("/imu/data") == std::make_pair(std::string("sensor_msgs/Imu"), 4u));
  CHECK(topics.at("/fix") == std::make_pair(std::string("sensor_msgs/NavSatFix"), 3u));
  CHECK(topics.size() == 6);
}
