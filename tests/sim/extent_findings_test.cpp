// The simulator against the findings of §3.1.3 (Figs. 3.4–3.6) on fixtures/scenarios/extent.json: planar
// black, white and reflective objects, 0.5 m wide, 3 m before a grey wall, scanned with first-echo
// evaluation from 1 to 10 m.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "sensors/scan_geometry.hpp"
#include "sim/simulation.hpp"

namespace {

using namespace fovx;
using namespace fovx::sim;

constexpr double kTrueWidth_m = 0.5;

struct Extents {
  double by_range_m = 0.0;      ///< d(D0, D1): first and last beam on the object
  double by_intensity_m = 0.0;  ///< d(U0, U1): first and last beam at nearly the centre's intensity
};

// The object's beams: the run of readings near the object's distance around the bearing of its centre.
Extents measured_extents(const Scenario& s, const SimulatedScan& scan, double distance_m, double east_m) {
  const double bearing = std::atan2(east_m, distance_m);
  const auto angle_of = [&](int i) { return s.laser.first_beam_angle_rad + i * s.laser.angular_step_rad; };
  int centre = 0;
  for (int i = 0; i < s.laser.beam_count; ++i) {
    if (std::abs(angle_of(i) - bearing) < std::abs(angle_of(centre) - bearing)) centre = i;
  }
  const auto on_object = [&](int i) {
    const double r = scan.readings[static_cast<std::size_t>(i)].range_m;
    return std::isfinite(r) && std::abs(r * std::cos(angle_of(i)) - distance_m) < 0.3;
  };
  REQUIRE(on_object(centre));
  int first = centre, last = centre;
  while (first > 0 && on_object(first - 1)) --first;
  while (last + 1 < s.laser.beam_count && on_object(last + 1)) ++last;
  const auto point = [&](int i) {
    return point_l_line_scanner(scan.readings[static_cast<std::size_t>(i)].range_m, angle_of(i));
  };
  // R0/R1: the outermost beams whose intensity reaches half the mean over the middle third of the run,
  // i.e. whose spot centre is still on the object. (§3.1.3 puts R0/R1 "just below the centre's average";
  // on an object seen at up to ±14° the centre's intensity itself falls by 10 % towards the sides, so a
  // criterion near the average would mistake that fall for the edge.)
  const int third = (last - first + 1) / 3;
  double mean = 0.0;
  for (int i = first + third; i <= last - third; ++i) mean += scan.readings[static_cast<std::size_t>(i)].intensity;
  mean /= (last - third) - (first + third) + 1;
  int r0 = first, r1 = last;
  while (scan.readings[static_cast<std::size_t>(r0)].intensity < 0.5 * mean) ++r0;
  while (scan.readings[static_cast<std::size_t>(r1)].intensity < 0.5 * mean) --r1;
  return Extents{(point(last) - point(first)).norm(), (point(r1) - point(r0)).norm()};
}

// Errors of the measured widths, averaged over the views at one distance.
struct Series {
  std::map<double, std::vector<Extents>> views_at_distance;
  std::vector<double> distances_m() const {
    std::vector<double> d;
    for (const auto& [distance, views] : views_at_distance) d.push_back(distance);
    return d;
  }
  double range_error_at(double distance_m) const { return mean_error(distance_m, &Extents::by_range_m); }
  double intensity_error_at(double distance_m) const { return mean_error(distance_m, &Extents::by_intensity_m); }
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
  double mean_error(double distance_m, double Extents::*width) const {
    const auto& views = views_at_distance.at(distance_m);
    double sum = 0.0;
    for (const Extents& e : views) sum += e.*width - kTrueWidth_m;
    return sum / static_cast<double>(views.size());
  }
};

std::map<std::string, Series> extent_series() {
  const Scenario s = prepared_scenario(load_scenario(FOVX_SOURCE_DIR "/fixtures/scenarios/extent.json"), {});
  const auto scans = simulate_scans(s, 0);
  const std::map<std::string, double> east_of{{"black", -0.8}, {"white", 0.0}, {"reflector", 0.8}};
  std::map<std::string, Series> series;
  for (std::size_t k = 0; k < scans.size(); ++k) {
    const Mat4 T_o_from_l = transform_o_from_b(s.trajectory.stations[k].pose) * s.truth.T_b_from_l();
    const Vec3 laser_o = T_o_from_l.topRightCorner<3, 1>();
    const double distance = std::round(-laser_o.x());
    const double yaw = s.trajectory.stations[k].pose.euler.psi_rad;
    for (const auto& [name, east] : east_of) {
      const double bearing_offset = std::atan2(east - laser_o.y(), -laser_o.x()) - yaw;
      const double along = std::hypot(east - laser_o.y(), -laser_o.x());
      series[name].views_at_distance[distance].push_back(
          measured_extents(s, scans[k], along * std::cos(bearing_offset), along * std::sin(bearing_offset)));
    }
  }
  return series;
}

}  // namespace

TEST_CASE("first echo makes an object look wider, the more so the higher its remission (Fig. 3.4)", "[sim][finding]") {
  const auto series = extent_series();
  for (const auto& [name, s] : series) {
    for (double d : s.distances_m()) {
      INFO(name << " at " << d << " m: width from ranges " << s.range_error_at(d) << " m too large");
      if (name != "black") CHECK(s.range_error_at(d) > 0.0);
    }
    INFO(name);
    CHECK(s.mean_over_distances(&Series::range_error_at, false) > 0.0);
  }
  const auto mean_range_error = [&](const std::string& name) {
    return series.at(name).mean_over_distances(&Series::range_error_at, false);
  };
  CHECK(mean_range_error("reflector") > mean_range_error("white"));
  CHECK(mean_range_error("white") > mean_range_error("black"));
  CHECK(series.at("reflector").range_error_slope() > series.at("white").range_error_slope());
  CHECK(series.at("white").range_error_slope() > series.at("black").range_error_slope());
}

TEST_CASE("for the reflective object the intensity-based width is closer to the truth (Fig. 3.6)", "[sim][finding]") {
  const Series reflector = extent_series().at("reflector");
  CHECK(reflector.mean_over_distances(&Series::intensity_error_at, true) <
        reflector.mean_over_distances(&Series::range_error_at, true));
}
