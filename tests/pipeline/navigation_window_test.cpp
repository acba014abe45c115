// The navigation read alongside a stream of scans (NavigationWindow): for every beam time of every
// scan it serves the solution that the whole recording's history serves, and it holds only a few.
#include <catch2/catch.hpp>

#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/pipeline/dataset_rays.hpp"
#include "fovx/pipeline/navigation_window.hpp"
#include "support/meadow40.hpp"

using namespace fovx;

TEST_CASE("a navigation window serves every beam the solution of the whole history, holding a few", "[map][analytic]") {
  dataset::DatasetReport report;
  const dataset::Dataset data = dataset::read_dataset(test::meadow_40_directory(), report);
  REQUIRE(report.ok());
  const std::optional<NavigationHistory> whole = navigation_history(data);
  REQUIRE(whole);
  NavigationWindow window(data.directory, data.manifest.origin);
  CHECK(window.first_solution_s() == whole->solutions().front().t_nav_s);
  std::size_t different = 0, largest = 0, beams = 0;
  for (const dataset::LaserScan& scan : data.scans) {
    const auto [t_first_s, t_last_s] = ScanRayMaker::beam_time_span_s(scan);
    const std::optional<NavigationHistory> part = window.history_for(t_first_s, t_last_s);
    REQUIRE(part);
    largest = std::max(largest, part->solutions().size());
    for (std::size_t i = 0; i < scan.ranges_m.size(); ++i, ++beams) {
      const double t = scan.t_start_s + static_cast<double>(i) * scan.beam_dt_s;
      const NavigationSolution* expected = whole->solution_for(t);
      const NavigationSolution* served = part->solution_for(t);
      if (expected == nullptr ? served != nullptr : served == nullptr || served->t_nav_s != expected->t_nav_s) ++different;
    }
  }
  CHECK(beams == data.scans.size() * 1081);
  CHECK(different == 0);
  // A scan lasts 25 ms and the solutions come every 20 ms: the window holds the one valid at the scan's
  // start, those within it, and the first after it.
  CHECK(largest <= 4);
  CHECK(largest < whole->solutions().size() / 10);
}

TEST_CASE("a navigation window of a dataset without navigation.csv serves nothing", "[map][analytic]") {
  NavigationWindow window("/nonexistent/fovx", Geodetic{52.0, 10.0, 0.0});
  CHECK(window.first_solution_s() == INFINITY);
  CHECK_FALSE(window.history_for(0.0, 1.0));
}
