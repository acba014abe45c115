// The dataset format: what is written is read back, invalid readings are counted, and every kind of
// damage is reported with file, line and field while the rest is still read.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/dataset/dataset_writer.hpp"
#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/geometry/rotation.hpp"

namespace {

namespace fs = std::filesystem;
using namespace fovx;
using namespace fovx::dataset;

Dataset small_dataset() {
  Dataset d;
  d.manifest.name = "small";
  d.manifest.origin = Geodetic{52.3, 10.5, 80.0};
  d.manifest.laser = LaserDescription{"test", 3, -0.5, 0.5, 0.001, 0.025, 0.1, 30.0};
  d.manifest.camera_model = "test";
  d.manifest.camera = Camera{8, 6, 5.0, 5.0, 0.0, 3.5, 2.5, {}};
  d.manifest.T_b_from_c = homogeneous_transform(rotation_b_from_s(EulerAngles{0.1, 0.2, 0.3}), Vec3(0.1, 0.2, 0.3));
  d.manifest.T_c_from_l = homogeneous_transform(Mat3::Identity(), Vec3(0, 0.07, 0));
  d.scans = {LaserScan{0, 0.0, 0.001, {1.5, INFINITY, std::nan("")}, {100, 0, 0}},
             LaserScan{1, 0.025, 0.001, {-INFINITY, 2.25, 29.0}, {50, 60, 1}}};
  d.frames = {CameraFrame{0, 0.013, {}}};
  NavigationRecord r;
  r.t_publish_s = 0.03;
  r.position = Geodetic{52.3, 10.5, 86.0};
  r.solution.v_o_b_m_s = Vec3(2, 0, 0);
  r.solution.euler = EulerAngles{0.01, -0.02, 0.5};
  d.navigation = {r};
  return d;
}

// A dataset written into a temporary directory that is removed again.
struct WrittenDataset {
  fs::path dir;
  WrittenDataset(const Dataset& d, const std::string& name) : dir(fs::temp_directory_path() / ("fovx_dataset_test_" + name)) {
    fs::remove_all(dir);
    write_dataset_tables(dir, d);
    cv::imwrite((dir / "camera" / frame_image_name(0)).string(), cv::Mat(6, 8, CV_8UC1, cv::Scalar(100)));
  }
  ~WrittenDataset() { fs::remove_all(dir); }
  WrittenDataset(const WrittenDataset&) = delete;
  WrittenDataset& operator=(const WrittenDataset&) = delete;
};

void replace_in(const fs::path& file, const std::string& from, const std::string& to) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  std::ofstream(file) << text;
}

std::vector<std::string> problems_of(const fs::path& dir) {
  DatasetReport report;
  read_dataset(dir, report, ReadOptions{true, {}});
  return report.problems;
}

bool mentions(const std::vector<std::string>& problems, const std::string& text) {
  for (const auto& p : problems) {
    if (p.find(text) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("a written dataset reads back as it was, invalid readings counted", "[dataset][analytic]") {
  const Dataset original = small_dataset();
  const WrittenDataset written(original, "roundtrip");
  const fs::path& dir = written.dir;
  DatasetReport report;
  const Dataset back = read_dataset(dir, report, ReadOptions{true, {}});
  INFO((report.problems.empty() ? "" : report.problems.front()));
  REQUIRE(report.ok());
  CHECK(back.manifest.laser.beam_count == 3);
  CHECK(back.manifest.T_b_from_c.isApprox(original.manifest.T_b_from_c, 1e-15));
  REQUIRE(back.scans.size() == 2);
  CHECK(back.scans[1].ranges_m[1] == 2.25);
  CHECK(back.scans[0].ranges_m[1] == INFINITY);
  CHECK(std::isnan(back.scans[0].ranges_m[2]));
  CHECK(report.readings.valid == 3);
  CHECK(report.readings.no_echo_inf == 1);
  CHECK(report.readings.invalid_nan == 1);
  CHECK(report.readings.too_close_neg_inf == 1);
  REQUIRE(back.navigation.size() == 1);
  // The WGS84 position 6 m above the origin is 6 m up in o (NED): down = −6.
  CHECK(back.navigation[0].solution.t_o_b_m.isApprox(Vec3(0, 0, -6), 1e-6));
  CHECK(back.navigation[0].solution.euler.psi_rad == 0.5);
  CHECK(report.images_checked == 1);
}

TEST_CASE("damaged files are reported with file and line, the other rows are still read", "[dataset][analytic]") {
  const Dataset d = small_dataset();
  const std::string scans = "laser/scans.csv";
  SECTION("a row with a cell missing") {
    const WrittenDataset written(d, "cells");
    const fs::path& dir = written.dir;
    replace_in(dir / scans, ",29,", ",");
    const auto problems = problems_of(dir);
    CHECK(mentions(problems, (dir / scans).string() + ":4: has 8 cells, the header names 9"));
  }
  SECTION("a range that is not a number, and one out of range") {
    const WrittenDataset written(d, "numbers");
    const fs::path& dir = written.dir;
    replace_in(dir / scans, "1.5,", "1.5x,");
    replace_in(dir / scans, ",29,", ",31,");
    DatasetReport report;
    const Dataset back = read_dataset(dir, report);
    CHECK(mentions(report.problems, ":3: field 'range_0_m': '1.5x' is not a number"));
    CHECK(mentions(report.problems, ":4: range in column 6 is outside [0, max_range_m]: 31"));
    CHECK(report.skipped_rows == 2);
  }
  SECTION("an index beyond int") {
    const WrittenDataset written(d, "index");
    const fs::path& dir = written.dir;
    // The reader cast 1e98 to int after finding it no integer (undefined; found by fuzz_dataset_truth).
    replace_in(dir / scans, "1,0.025,", "1e98,0.025,");
    CHECK(mentions(problems_of(dir), ":4: field 'scan': must be an integer"));
  }
  SECTION("scan times that go back") {
    const WrittenDataset written(d, "times");
    const fs::path& dir = written.dir;
    replace_in(dir / scans, "1,0.025,", "1,-0.025,");
    CHECK(mentions(problems_of(dir), ":4: field 't_start_s': must increase"));
  }
  SECTION("a navigation solution published before it is valid") {
    const WrittenDataset written(d, "latency");
    const fs::path& dir = written.dir;
    replace_in(dir / "navigation.csv", "0,0.03,", "0,-0.03,");
    CHECK(mentions(problems_of(dir), "navigation.csv:3: field 't_publish_s': a solution cannot be published"));
  }
  SECTION("a height beyond the atmosphere") {
    const WrittenDataset written(d, "height");
    const fs::path& dir = written.dir;
    // Accepted by the check, it would make mapping fail far from any file and line.
    replace_in(dir / "navigation.csv", ",86,", ",1e300,");
    CHECK(mentions(problems_of(dir), "navigation.csv:3: field 'h_m': must lie in [-11000, 100000] m"));
  }
  SECTION("a missing image and an image of the wrong size") {
    const WrittenDataset written(d, "images");
    const fs::path& dir = written.dir;
    fs::remove(dir / "camera" / frame_image_name(0));
    CHECK(mentions(problems_of(dir), "camera/frames.csv:3: field 'image':"));
    cv::imwrite((dir / "camera" / frame_image_name(0)).string(), cv::Mat(5, 8, CV_8UC1, cv::Scalar(1)));
    CHECK(mentions(problems_of(dir), "is 8×5, the manifest says 8×6"));
  }
  SECTION("a manifest with a focal length of zero") {
    const WrittenDataset written(d, "manifest");
    const fs::path& dir = written.dir;
    replace_in(dir / "manifest.json", "\"fx_px\": 5.0", "\"fx_px\": 0.0");
    const auto problems = problems_of(dir);
    REQUIRE(problems.size() == 1);
    CHECK(problems[0].find("manifest.json:") != std::string::npos);
    CHECK(problems[0].find("field 'camera/fx_px': must be > 0") != std::string::npos);
  }
  SECTION("a rotation that is not one") {
    const WrittenDataset written(d, "rotation");
    const fs::path& dir = written.dir;
    const Mat4 T = d.manifest.T_b_from_c;
    std::ostringstream entry;
    entry << nlohmann::json(T(0, 0)).dump();
    replace_in(dir / "manifest.json", entry.str(), "2.0");
    CHECK(mentions(problems_of(dir), "field 'extrinsics/T_b_from_c/rotation': is not a rotation"));
  }
  SECTION("a scans file with a wrong header") {
    const WrittenDataset written(d, "header");
    const fs::path& dir = written.dir;
    replace_in(dir / scans, "range_2_m", "range_two");
    CHECK(mentions(problems_of(dir), "laser/scans.csv: the header must be: scan,t_start_s,beam_dt_s,range_0_m"));
  }
  SECTION("an image name that leaves camera/") {
    const WrittenDataset written(d, "escape");
    const fs::path& dir = written.dir;
    // Before the check the reader opened any path a row named (a probe read ../../etc/passwd).
    fs::copy_file(dir / "camera" / frame_image_name(0), dir / "outside.png");
    replace_in(dir / "camera/frames.csv", frame_image_name(0), "../outside.png");
    const auto problems = problems_of(dir);
    CHECK(mentions(problems, "camera/frames.csv:3: field 'image': '../outside.png' must be a file name inside camera/"));
    replace_in(dir / "camera/frames.csv", "../outside.png", "..");
    CHECK(mentions(problems_of(dir), "field 'image': '..' must be a file name inside camera/"));
  }
  SECTION("an image name the file system cannot look up, and one naming a directory") {
    const WrittenDataset written(d, "lookup");
    const fs::path& dir = written.dir;
    const fs::path frames = dir / "camera/frames.csv";
    // A name longer than NAME_MAX escaped the reader as std::filesystem::filesystem_error (a fuzz finding of
    // dataset_frames); `dataset check` then printed the bare exception, without file or line.
    const std::string too_long(300, 'x');
    replace_in(frames, frame_image_name(0), too_long);
    CHECK(mentions(problems_of(dir), "camera/frames.csv:3: field 'image': " + (dir / "camera" / too_long).string() +
                                         " cannot be looked up: File name too long"));
    replace_in(frames, too_long, "loop.png");
    fs::create_symlink("loop.png", dir / "camera/loop.png");
    CHECK(mentions(problems_of(dir), "camera/frames.csv:3: field 'image': " + (dir / "camera/loop.png").string() +
                                         " cannot be looked up: Too many levels of symbolic links"));
    replace_in(frames, "loop.png", "folder.png");
    fs::create_directory(dir / "camera/folder.png");
    CHECK(mentions(problems_of(dir), (dir / "camera/folder.png").string() + " is not a regular file"));
  }
  SECTION("not a directory") { CHECK(mentions(problems_of("/nonexistent/fovx"), "is not a directory")); }
}

TEST_CASE("each truth row names the beam or frame it stands for, in order", "[dataset][analytic]") {
  // The fuzz template is a simulated dataset with truth: 2 scans of 11 beams, 2 frames.
  const fs::path dir = fs::temp_directory_path() / "fovx_dataset_test_truth";
  const auto fresh_copy = [&] {
    fs::remove_all(dir);
    fs::copy(fs::path(FOVX_SOURCE_DIR) / "fixtures/fuzz/dataset-template", dir, fs::copy_options::recursive);
  };
  fresh_copy();
  REQUIRE(problems_of(dir).empty());
  const fs::path beams = dir / "truth/beam_poses.csv", exposures = dir / "truth/exposure_poses.csv";
  SECTION("a beam index out of order") {
    replace_in(beams, "\n0,1,", "\n0,7,");
    CHECK(mentions(problems_of(dir), beams.string() + ":4: field 'beam': must be 1"));
  }
  SECTION("a scan index that is not the scan's") {
    replace_in(beams, "\n1,0,", "\n5,0,");
    CHECK(mentions(problems_of(dir), beams.string() + ":14: field 'scan': must be 1"));
  }
  SECTION("a negative beam index") {
    replace_in(beams, "\n0,1,", "\n0,-1,");
    CHECK(mentions(problems_of(dir), ":4: field 'beam': must be 1"));
  }
  SECTION("an exposure of another frame") {
    replace_in(exposures, "\n1,", "\n4,");
    CHECK(mentions(problems_of(dir), exposures.string() + ":4: field 'frame': must be 1"));
  }
  fs::remove_all(dir);
}
