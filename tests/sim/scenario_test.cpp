// The scenario files: they load, they hold the dissertation's numbers, and a bad value is reported with
// file, line and field.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fovx/core/file_error.hpp"
#include "fovx/geometry/rotation.hpp"
#include "fovx/sim/simulation.hpp"

namespace {

namespace fs = std::filesystem;
using namespace fovx;
using namespace fovx::sim;

const fs::path kScenarios = fs::path(FOVX_SOURCE_DIR) / "fixtures" / "scenarios";

std::string text_of(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// meadow.json with one piece of text replaced, written to a temporary file; the line of the replacement.
struct EditedScenario {
  fs::path file;
  int line = 0;
};

EditedScenario meadow_with(const std::string& from, const std::string& to) {
  std::string text = text_of(kScenarios / "meadow.json");
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  // The copy lives elsewhere: its photographs are named where the original finds them.
  for (auto photo = text.find("\"../textures/"); photo != std::string::npos; photo = text.find("\"../textures/", photo)) {
    text.replace(photo + 1, 2, (kScenarios / "..").string());
  }
  EditedScenario edited{fs::temp_directory_path() / "fovx_scenario_test.json",
                        1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'))};
  std::ofstream(edited.file) << text;
  return edited;
}

// ":N:", as a message shows a line (built with a stream: GCC 12 warns wrongly on ":" + std::string).
std::string line_marker(int line) {
  std::ostringstream s;
  s << ':' << line << ':';
  return s.str();
}

std::string load_error(const fs::path& file) {
  try {
    load_scenario(file);
  } catch (const FileError& e) {
    return e.what();
  }
  return "(loaded)";
}

}  // namespace

TEST_CASE("every scenario file loads", "[sim][analytic]") {
  for (const auto& entry : fs::directory_iterator(kScenarios)) {
    INFO(entry.path());
    CHECK_NOTHROW(load_scenario(entry.path()));
  }
}

TEST_CASE("meadow has the overflight of §4.6.2: 646 scans in 16.15 s, and about 485 frames at 30 Hz", "[sim][analytic]") {
  const Scenario s = prepared_scenario(load_scenario(kScenarios / "meadow.json"), {});
  CHECK(scan_start_times(s).size() == 646);
  CHECK(exposure_times(s).size() == 485);
  CHECK(s.laser.beam_count == 1081);
  CHECK(s.laser.max_range_m == 30.0);
  CHECK(s.camera.fx_px == 580.0);
  // The laser's central beam meets the ground at about 70° from the normal (§3.2.5, Fig. 4.25 mounting).
  const NavigationSolution level = true_state_at(s.trajectory, 0.0);
  const Mat4 T_o_from_l = transform_o_from_b(PoseAtTime{level.t_o_b_m, EulerAngles{0, 0, 0}}) * s.truth.T_b_from_l();
  const Vec3 axis_o = T_o_from_l.topLeftCorner<3, 3>().col(2);
  CHECK(std::acos(axis_o.z()) * 180.0 / M_PI == Approx(70.0).margin(1.0));
}

TEST_CASE("the shortened variants keep their base and cut it", "[sim][analytic]") {
  const Scenario s = prepared_scenario(load_scenario(kScenarios / "meadow-short.json"), {});
  CHECK(s.name == "meadow-short");
  CHECK(scan_start_times(s).size() == 12);
  const Scenario views = prepared_scenario(load_scenario(kScenarios / "calib-target-short.json"), {});
  CHECK(views.trajectory.stations.size() == 4);
}

TEST_CASE("a variant naming a base the file system cannot look up is rejected under variant_of", "[sim][analytic]") {
  // A name longer than NAME_MAX escaped load_scenario as std::filesystem::filesystem_error, not a FileError.
  const fs::path file = fs::temp_directory_path() / "fovx_scenario_variant_test.json";
  std::ofstream(file) << "{\"scenario\": \"v\", \"description\": \"d\", \"variant_of\": \"" << std::string(300, 'x') << "\", \"scans\": 1}";
  const std::string message = load_error(file);
  INFO(message);
  CHECK(message.rfind(file.string() + ":1:", 0) == 0);
  CHECK(message.find("field 'variant_of': names a file that cannot be looked up (File name too long)") != std::string::npos);
  fs::remove(file);
}

TEST_CASE("calib-target: the true mounting is off the nominal by centimetres and degrees", "[sim][analytic]") {
  const Scenario s = prepared_scenario(load_scenario(kScenarios / "calib-target.json"), {});
  CHECK(s.trajectory.stations.size() == 30);
  const Mat4 T_diff = s.nominal.T_c_from_l.inverse() * s.truth.T_c_from_l;
  const double metres = T_diff.topRightCorner<3, 1>().norm();
  const double degrees = Eigen::AngleAxisd(Mat3(T_diff.topLeftCorner<3, 3>())).angle() * 180.0 / M_PI;
  CHECK(metres > 0.01);
  CHECK(metres < 0.1);
  CHECK(degrees > 1.0);
  CHECK(degrees < 5.0);
}

TEST_CASE("impossible parameters are rejected with file, line and field", "[sim][analytic]") {
  struct Case {
    std::string from, to, field, reason;
  };
  const std::vector<Case> cases{
      {"\"preset\": \"hokuyo_utm_30lx\",", "\"preset\": \"hokuyo_utm_30lx\", \"beam_count\": 0,", "laser/beam_count",
       "must lie in [1, 100000]"},
      {"\"preset\": \"hokuyo_utm_30lx\",", "\"preset\": \"hokuyo_utm_30lx\", \"max_range_m\": -30,", "laser/max_range_m", "must be > 0"},
      {"\"preset\": \"imagingsource_dmk_21f04\",", "\"preset\": \"imagingsource_dmk_21f04\", \"focal_length_px\": 0,",
       "camera/focal_length_px", "must be > 0"},
      {"\"preset\": \"imagingsource_dmk_21f04\",", "\"preset\": \"imagingsource_dmk_21f04\", \"frame_rate_hz\": 0,", "camera/frame_rate_hz",
       "must be > 0"},
      {"\"material\": \"post\"", "\"material\": \"steel\"", "scene/objects/1/material", "names no material"},
      {"\"w_hit\": 1.0", "\"w_hit\": 0.9", "laser/beam_model", "must sum to 1"},
      // A relief the ray cast cannot march, a correlation without time, a draped patch that is not flat.
      {"\"amplitude_m\": 0.03, \"wavelength_m\": 7.0", "\"amplitude_m\": 0.3, \"wavelength_m\": 7.0", "scene/objects/0/undulations",
       "steeper than a meadow"},
      {"\"wavelength_m\": 7.0", "\"wavelength_m\": 0.5", "scene/objects/0/undulations/2/wavelength_m", "must lie in [1, 100000]"},
      {"\"attitude_time_constant_s\": 5.0", "\"attitude_time_constant_s\": 0", "navigation/correlated/attitude_time_constant_s",
       "must lie in [0.001, "},
      {"\"half_u_o_m\": [10.0, 0.0, 0.0]", "\"half_u_o_m\": [10.0, 0.0, 0.1]", "scene/objects/5/on_ground", "needs horizontal"},
      {"\"period_s\": 2.3", "\"periode_s\": 2.3", "trajectory/oscillations/0/periode_s", "unknown member"},
      {"\"duration_s\": 16.15", "\"duration_s\": \"long\"", "trajectory/duration_s", "must be a number"},
      // The limits of docs/simulator.md: before them a few bytes asked for a run without end.
      {"\"duration_s\": 16.15", "\"duration_s\": 3600.5", "trajectory/duration_s", "must be ≤ 3600"},
      {"\"post_spacing_m\": 2.5", "\"post_spacing_m\": 1e-300", "scene/objects/6/post_spacing_m", "more than 100 000 spans"},
      {"\"preset\": \"hokuyo_utm_30lx\",", "\"preset\": \"hokuyo_utm_30lx\", \"scan_rate_hz\": 1e9,", "laser/scan_rate_hz",
       "must be ≤ 1000"},
      {"\"preset\": \"imagingsource_dmk_21f04\",", "\"preset\": \"imagingsource_dmk_21f04\", \"frame_rate_hz\": 1000.5,",
       "camera/frame_rate_hz", "must be ≤ 1000"},
      // Values within their limits whose products are not: an hour of the meadow's laser (1.6e8 beams),
      // 16 s of a 4000 x 4000 px camera at 100 Hz (2.6e10 px).
      {"\"duration_s\": 16.15", "\"duration_s\": 3600", "trajectory", "laser beams (duration x scan_rate_hz x beam_count); at most 5e7"},
      {"\"preset\": \"imagingsource_dmk_21f04\",",
       "\"preset\": \"imagingsource_dmk_21f04\", \"frame_rate_hz\": 100, \"width_px\": 4000, \"height_px\": 4000,", "trajectory",
       "pixels (duration x frame_rate_hz x width x height); at most 1e10"},
  };
  for (const Case& c : cases) {
    const EditedScenario edited = meadow_with(c.from, c.to);
    const std::string message = load_error(edited.file);
    INFO(message);
    CHECK(message.rfind(edited.file.string(), 0) == 0);
    CHECK(message.find("field '" + c.field + "'") != std::string::npos);
    CHECK(message.find(c.reason) != std::string::npos);
    if (c.field.find("objects") == std::string::npos && c.field != "laser/beam_model" && c.field != "trajectory") {
      CHECK(message.find(line_marker(edited.line)) != std::string::npos);
    }
  }
  const EditedScenario broken = meadow_with("\"seed\": 20160415,", "\"seed\": 20160415");
  const std::string message = load_error(broken.file);
  CHECK(message.find(line_marker(broken.line + 1) + " not valid JSON") != std::string::npos);
  fs::remove(broken.file);
}
