// The simulator against the findings of §3.1.3 (Figs. 3.4–3.6) on fixtures/scenarios/extent.json: planar
// black, white and reflective objects, 0.5 m wide, 3 m before a grey wall, scanned with first-echo
// evaluation from 1 to 10 m; the widths measured by sim/extent_study.hpp.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "fovx/sim/extent_study.hpp"
#include "fovx/sim/simulation.hpp"
#include "support/tolerances.hpp"

namespace {

using namespace fovx;
using namespace fovx::sim;

// Errors of the measured widths, averaged over the views at one distance.
struct Series {
  std::map<double, std::vector<ExtentMeasurement>> views_at_distance;
  std::vector<double> distances_m() const {
    std::vector<double> d;
    for (const auto& [distance, views] : views_at_distance) d.push_back(distance);
    return d;
  }
  double range_error_at(double distance_m) const { return mean_error(distance_m, &ExtentMeasurement::by_range_m); }
  double intensity_error_at(double distance_m) const { return mean_error(distance_m, &ExtentMeasurement::by_intensity_m); }
  double mean_over_distances(double (Series::*error_at)(double) const, bool absolute) const {
    double sum = 0.0;
    for (double d : distances_m()) sum += absolute ? std::abs((this->*error_at)(d)) : (this->*error_at)(d);
    return sum / static_cast<double>(views_at_distance.size());
  }
  double range_error_slope() const {  // least-squares slope of the range-based error over the distance
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (double d : distances_m()) {
      sx += d;
      sy += range_error_at(d);
      sxx += d * d;
      sxy += d * range_error_at(d);
    }
    const double n = static_cast<double>(views_at_distance.size());
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
  }

private:
  double mean_error(double distance_m, double ExtentMeasurement::*width) const {
    const auto& views = views_at_distance.at(distance_m);
    double sum = 0.0;
    for (const ExtentMeasurement& e : views) sum += e.*width - e.true_width_m;
    return sum / static_cast<double>(views.size());
  }
};

const std::map<std::string, Series>& extent_series() {
  static const std::map<std::string, Series> series = [] {
    const Scenario s = prepared_scenario(load_scenario(FOVX_SOURCE_DIR "/fixtures/scenarios/extent.json"), {});
    std::map<std::string, Series> out;
    for (const ExtentMeasurement& m : extent_measurements(s, simulate_scans(s, 0))) {
      out[m.material].views_at_distance[std::round(m.distance_m)].push_back(m);
    }
    return out;
  }();
  return series;
}

}  // namespace

TEST_CASE("every plate is measured at every distance, 0.5 m wide, 1 to 10 m away", "[sim][finding]") {
  const auto& series = extent_series();
  REQUIRE(series.size() == 3);
  for (const auto& [name, s] : series) {
    INFO(name);
    CHECK(s.distances_m().size() == 10);
    CHECK(s.distances_m().front() == 1.0);
    CHECK(s.distances_m().back() == 10.0);
    for (const auto& [distance, views] : s.views_at_distance) {
      CHECK(views.size() == 4);
      for (const auto& v : views) CHECK(v.true_width_m == fovx::test::near_exact(0.5));
    }
  }
}

TEST_CASE("first echo makes an object look wider, the more so the higher its remission (Fig. 3.4)", "[sim][finding]") {
  const auto& series = extent_series();
  for (const auto& [name, s] : series) {
    for (double d : s.distances_m()) {
      INFO(name << " at " << d << " m: width from ranges " << s.range_error_at(d) << " m too large");
      if (name != "matt_black") CHECK(s.range_error_at(d) > 0.0);
    }
    INFO(name);
    CHECK(s.mean_over_distances(&Series::range_error_at, false) > 0.0);
  }
  const auto mean_range_error = [&](const std::string& name) {
    return series.at(name).mean_over_distances(&Series::range_error_at, false);
  };
  CHECK(mean_range_error("reflector_foil") > mean_range_error("matt_white"));
  CHECK(mean_range_error("matt_white") > mean_range_error("matt_black"));
  CHECK(series.at("reflector_foil").range_error_slope() > series.at("matt_white").range_error_slope());
  CHECK(series.at("matt_white").range_error_slope() > series.at("matt_black").range_error_slope());
}

TEST_CASE("for the reflective object the intensity-based width is closer to the truth (Fig. 3.6)", "[sim][finding]") {
  const Series& reflector = extent_series().at("reflector_foil");
  CHECK(reflector.mean_over_distances(&Series::intensity_error_at, true) < reflector.mean_over_distances(&Series::range_error_at, true));
}
