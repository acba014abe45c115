// Whole simulated datasets: byte-identical for the same scenario and seed whatever the threads, accepted
// by the dataset check, and consistent with their own truth.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/sim/simulation.hpp"
#include "support/temp_files.hpp"

namespace {

namespace fs = std::filesystem;
using namespace fovx;
using namespace fovx::sim;
using test::bytes_of;
using test::TempDir;

const fs::path kScenarios = fs::path(FOVX_SOURCE_DIR) / "fixtures" / "scenarios";

// Every file below dir, by relative path, with its bytes.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) out[fs::relative(entry.path(), dir).string()] = bytes_of(entry.path());
  }
  return out;
}

SimulationSummary simulate(const std::string& scenario, const fs::path& dir, SimulationOptions options) {
  const Scenario s = prepared_scenario(load_scenario(kScenarios / (scenario + ".json")), options);
  return simulate_dataset(s, options, dir);
}

}  // namespace

TEST_CASE("the same scenario and seed give byte-identical datasets, with one thread or two", "[sim][determinism]") {
  const TempDir one("fovx_simulation_test_one", false), two("fovx_simulation_test_two", false), other("fovx_simulation_test_other", false);
  SimulationOptions options;
  options.max_scans = 4;
  options.threads = 1;
  simulate("meadow", one.path, options);
  options.threads = 2;
  simulate("meadow", two.path, options);
  const auto a = contents(one.path), b = contents(two.path);
  CHECK(a.size() >= 8);  // manifest, scans, frames, navigation, truth ×4, images
  CHECK(a == b);
  options.seed = 99;
  simulate("meadow", other.path, options);
  const auto c = contents(other.path);
  CHECK(c.at("laser/scans.csv") != a.at("laser/scans.csv"));
  CHECK(c.at("truth/beam_poses.csv") == a.at("truth/beam_poses.csv"));  // the flight is the same
}

TEST_CASE("simulating into a directory replaces an earlier dataset there, and refuses anything else", "[sim][analytic]") {
  const TempDir dir("fovx_simulation_test_replace", false);
  SimulationOptions options;
  options.max_scans = 4;
  simulate("meadow", dir.path, options);
  options.max_scans = 2;
  const auto summary = simulate("meadow", dir.path, options);
  dataset::DatasetReport report;
  const auto data = dataset::read_dataset(dir.path, report, {true, {}});
  CHECK(report.ok());
  CHECK(data.frames.size() == static_cast<std::size_t>(summary.frames));
  std::size_t images = 0;
  for (const auto& entry : fs::directory_iterator(dir.path / "camera")) images += entry.path().extension() == ".png";
  CHECK(images == data.frames.size());
  const TempDir foreign("fovx_simulation_test_foreign", false);
  fs::create_directories(foreign.path);
  std::ofstream(foreign.path / "notes.txt") << "mine";
  CHECK_THROWS_WITH(simulate("meadow", foreign.path, options), Catch::Contains("refusing to write into it"));
}

TEST_CASE("simulate never deletes what is not a fovx dataset, and keeps the old dataset until the new one is whole", "[sim][analytic]") {
  SimulationOptions options;
  options.max_scans = 2;
  // A directory that merely has a file named manifest.json is not a dataset: nothing in it is touched.
  const TempDir foreign("fovx_simulation_test_foreign_manifest", false);
  fs::create_directories(foreign.path / "camera");
  std::ofstream(foreign.path / "manifest.json") << "{\"name\": \"my project\"}";
  std::ofstream(foreign.path / "camera" / "holiday.png") << "mine";
  CHECK_THROWS_WITH(simulate("meadow", foreign.path, options), Catch::Contains("is neither empty nor a fovx dataset"));
  CHECK(bytes_of(foreign.path / "camera" / "holiday.png") == "mine");
  CHECK(bytes_of(foreign.path / "manifest.json") == "{\"name\": \"my project\"}");

  // A failure while writing leaves the old dataset as it was: here the staging place is taken by a file.
  const TempDir dir("fovx_simulation_test_staged", false);
  simulate("meadow", dir.path, options);
  std::ofstream(dir.path / "notes.txt") << "kept";
  const auto before = contents(dir.path);
  const fs::path staging = dir.path.parent_path() / ".fovx_simulation_test_staged.fovx-partial";
  std::ofstream(staging) << "in the way";
  CHECK_THROWS_WITH(simulate("meadow", dir.path, options), Catch::Contains("is not a staging directory of fovx"));
  CHECK(contents(dir.path) == before);
  fs::remove(staging);

  // Re-simulated: the dataset is new, what else the directory held stays — also a file of the user's
  // inside a part of the dataset (not deleted with the old camera/) — and no staging is left.
  std::ofstream(dir.path / "camera" / "holiday.png") << "mine";
  fs::create_directories(dir.path / "truth" / "mine");
  std::ofstream(dir.path / "truth" / "mine" / "notes.txt") << "mine too";
  options.max_scans = 1;
  const auto summary = simulate("meadow", dir.path, options);
  CHECK(bytes_of(dir.path / "notes.txt") == "kept");
  CHECK(bytes_of(dir.path / "camera" / "holiday.png") == "mine");
  CHECK(bytes_of(dir.path / "truth" / "mine" / "notes.txt") == "mine too");
  CHECK_FALSE(fs::exists(staging));
  dataset::DatasetReport report;
  const auto data = dataset::read_dataset(dir.path, report, {true, {}});
  CHECK(report.ok());
  CHECK(static_cast<int>(data.scans.size()) == summary.scans);
  CHECK(contents(dir.path) != before);

  // A dataset written before the marker that names its files: its parts are taken to be the run's.
  REQUIRE(fs::remove(dir.path / ".fovx-result.json"));
  simulate("meadow", dir.path, options);
  CHECK(bytes_of(dir.path / "notes.txt") == "kept");
  CHECK(fs::exists(dir.path / ".fovx-result.json"));
}

TEST_CASE("the short meadow and calibration datasets pass the check and agree with their truth", "[sim][analytic]") {
  for (const std::string name : {"meadow-short", "calib-target-short"}) {
    INFO(name);
    const TempDir dir("fovx_simulation_test_" + name, false);
    SimulationOptions options;
    options.picture_frame = 0;
    const auto summary = simulate(name, dir.path, options);
    dataset::DatasetReport report;
    const auto data = dataset::read_dataset(dir.path, report, {true, {}});
    INFO((report.problems.empty() ? "" : report.problems.front()));
    REQUIRE(report.ok());
    CHECK(data.scans.size() == static_cast<std::size_t>(summary.scans));
    REQUIRE(data.truth);
    CHECK(data.truth->beams.size() == data.scans.size() * 1081);
    CHECK(report.readings.valid > 1000);
    CHECK(summary.pictures.size() == 2);
    // Most valid readings lie within 3σ of the true range of their central ray (edge hits and the
    // beam model's outliers are the rest).
    std::size_t near = 0, valid = 0;
    for (const auto& b : data.truth->beams) {
      const double r = data.scans[static_cast<std::size_t>(b.scan)].ranges_m[static_cast<std::size_t>(b.beam)];
      if (!std::isfinite(r) || !std::isfinite(b.true_range_m)) continue;
      ++valid;
      near += std::abs(r - b.true_range_m) < 0.03;
    }
    CHECK(static_cast<double>(near) > 0.9 * static_cast<double>(valid));
  }
}
