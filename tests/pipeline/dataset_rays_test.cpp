// A simulated dataset's scans as rays in o: they start where the laser truly was and end near the true
// surface points, within the navigation noise the scenario states.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/pipeline/dataset_rays.hpp"
#include "fovx/sim/simulation.hpp"

namespace {

namespace fs = std::filesystem;
using namespace fovx;

}  // namespace

TEST_CASE("a simulated dataset's rays start at the true laser position and end at the true surface", "[map][analytic]") {
  const fs::path dir = fs::temp_directory_path() / "fovx_dataset_rays_test";
  fs::remove_all(dir);
  sim::SimulationOptions options;
  options.max_scans = 3;
  const auto scenario = sim::prepared_scenario(sim::load_scenario(FOVX_SOURCE_DIR "/fixtures/scenarios/meadow.json"), options);
  sim::simulate_dataset(scenario, options, dir);
  dataset::DatasetReport report;
  const auto data = dataset::read_dataset(dir, report);
  REQUIRE(report.ok());
  RayCounts counts;
  const auto scans = dataset_scan_rays(data, counts);
  REQUIRE(scans.size() == 3);
  CHECK(counts.used + counts.no_echo + counts.too_close + counts.invalid + counts.before_navigation == 3 * 1081);
  CHECK(counts.used > 500);
  // The true laser position of beam 540 of scan 1 against the ray's origin: the navigation errs by
  // σ = 5, 5, 8 cm in position and 0.1–0.3° in attitude (meadow.json), with a lever arm of 0.3 m.
  const auto& truth = data.truth->beams[1081 + 540];
  const Mat4 T_o_from_l = transform_o_from_b(truth.pose_b) * data.truth->T_b_from_c * data.truth->T_c_from_l;
  double nearest = 1e9;
  for (const LaserRay& ray : scans[1].rays) nearest = std::min(nearest, (ray.origin_o - T_o_from_l.topRightCorner<3, 1>()).norm());
  CHECK(nearest < 0.35);
  // Ground points end near the ground's relief within noise, footprint and navigation error (3.75σ of the
  // vertical position error, 3.5 cm of attitude error at 20 m).
  const sim::GroundPlane& ground = scenario.scene.grounds.front();
  int near_ground = 0;
  for (const LaserRay& ray : scans[1].rays) {
    near_ground += std::abs(ray.end_o.z() - sim::ground_down_at(ground, ray.end_o.x(), ray.end_o.y())) < 0.3;
  }
  CHECK(near_ground > 0.9 * static_cast<double>(scans[1].rays.size()));
  fs::remove_all(dir);
}
