#include "fovx/calibration/laser_target.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/sensors/scan_geometry.hpp"

namespace fovx {
namespace {

bool finite_reading(const TargetScan& s, int i) { return std::isfinite(s.ranges_m[static_cast<std::size_t>(i)]); }

Vec3 point_of(const TargetScan& s, int i) {
  return point_l_line_scanner(s.ranges_m[static_cast<std::size_t>(i)], s.first_beam_angle_rad + i * s.angular_step_rad);
}

// I·r² is proportional to ρ·cos Θ (EQ-2.18): it compares surfaces at different distances.
double normalised_intensity(const TargetScan& s, int i) {
  const double r = s.ranges_m[static_cast<std::size_t>(i)];
  return s.intensities[static_cast<std::size_t>(i)] * r * r;
}

double median_normalised_intensity(const TargetScan& s) {
  std::vector<double> values;
  for (std::size_t i = 0; i < s.intensities.size(); ++i) {
    if (std::isfinite(s.ranges_m[i])) values.push_back(normalised_intensity(s, static_cast<int>(i)));
  }
  if (values.empty()) return 0.0;
  std::nth_element(values.begin(), values.begin() + static_cast<long>(values.size() / 2), values.end());
  return values[values.size() / 2];
}

// True when beams i and j (neighbours) see one surface.
bool same_surface(const TargetScan& s, int i, int j, double max_step) {
  return finite_reading(s, i) && finite_reading(s, j) &&
         std::abs(s.ranges_m[static_cast<std::size_t>(i)] - s.ranges_m[static_cast<std::size_t>(j)]) <= max_step;
}

// Local maxima of the intensity above both thresholds, on finite readings whose range agrees with a
// neighbour's (a peak with an outlier range cannot be placed).
std::vector<int> peak_candidates(const TargetScan& s, const TargetSearch& search) {
  const double normalised_floor = search.peak_to_median * median_normalised_intensity(s);
  std::vector<int> peaks;
  const int n = static_cast<int>(s.ranges_m.size());
  for (int i = 0; i < n; ++i) {
    const double v = s.intensities[static_cast<std::size_t>(i)];
    if (!finite_reading(s, i) || v < search.min_peak_intensity || normalised_intensity(s, i) < normalised_floor) continue;
    if (!same_surface(s, i, std::max(i - 1, 0), search.max_range_step_m) &&
        !same_surface(s, i, std::min(i + 1, n - 1), search.max_range_step_m)) {
      continue;
    }
    const double left = i > 0 ? s.intensities[static_cast<std::size_t>(i - 1)] : -1.0;
    const double right = i + 1 < n ? s.intensities[static_cast<std::size_t>(i + 1)] : -1.0;
    if (v >= left && v > right) peaks.push_back(i);
  }
  return peaks;
}

// The beams strictly between a and b whose points lie within max_step of the chord from a's point to
// b's: the planar target between the strips (the rest are the beam model's outliers).
std::vector<Vec3> points_on_chord(const TargetScan& s, int a, int b, double max_step) {
  const Vec3 pa = point_of(s, a), pb = point_of(s, b);
  const Vec3 along = (pb - pa).normalized();
  std::vector<Vec3> on;
  for (int i = a + 1; i < b; ++i) {
    if (!finite_reading(s, i)) continue;
    const Vec3 p = point_of(s, i);
    if ((p - pa).cross(along).norm() <= max_step) on.push_back(p);
  }
  return on;
}

// The outermost beam from start in direction step (±1) on the same surface, stepping over single outliers.
int flank(const TargetScan& s, int start, int step, double max_step) {
  const int n = static_cast<int>(s.ranges_m.size());
  int edge = start;
  for (int next = start + step; next >= 0 && next < n; next += step) {
    if (same_surface(s, edge, next, max_step)) {
      edge = next;
    } else if (next + step >= 0 && next + step < n && same_surface(s, edge, next + step, max_step)) {
      edge = next += step;
    } else {
      break;
    }
  }
  return edge;
}

double line_rms(const Line3& line, const std::vector<Vec3>& points) {
  double sum = 0.0;
  for (const Vec3& p : points) sum += (p - line.m0).cross(line.n).squaredNorm();
  return std::sqrt(sum / static_cast<double>(points.size()));
}

// Every beam's angle first + i·step must lie in [−π, π] (ALG-line-scanner-point): the ends are checked here, by the
// inputs' names, because point_of would reject a beam's angle under its own parameter's name.
void require_beam_angles(const TargetScan& scan) {
  require_in_range(scan.first_beam_angle_rad, -std::numbers::pi, std::numbers::pi, "scan.first_beam_angle_rad");
  require_finite(scan.angular_step_rad, "scan.angular_step_rad");
  if (scan.ranges_m.empty()) return;
  const double last_rad = scan.first_beam_angle_rad + static_cast<double>(scan.ranges_m.size() - 1) * scan.angular_step_rad;
  if (!(std::abs(last_rad) <= std::numbers::pi)) {
    throw InvalidArgument("scan.angular_step_rad",
                          "puts the last beam's angle first_beam_angle_rad + (n − 1)·angular_step_rad outside [−π, π]");
  }
}

}  // namespace

std::optional<LaserTargetFeatures> laser_target_features(const TargetScan& scan, const TargetSearch& search, std::string& why_not) {
  if (scan.ranges_m.size() != scan.intensities.size()) throw InvalidArgument("scan", "needs one intensity per range");
  // A range may be any REP-117 reading (a non-finite one is skipped); an intensity is always measured.
  for (const double intensity : scan.intensities) {
    require_finite(intensity, "scan.intensities");
    require_non_negative(intensity, "scan.intensities");
  }
  require_beam_angles(scan);
  const std::vector<int> peaks = peak_candidates(scan, search);
  if (peaks.size() < 2) {
    why_not = "fewer than two reflector peaks (" + std::to_string(peaks.size()) + " above the threshold)";
    return std::nullopt;
  }
  // The pair: on one continuous surface, as far apart as the legs can be, the strongest such pair.
  std::optional<std::pair<int, int>> best;
  double best_strength = -1.0;
  for (std::size_t i = 0; i < peaks.size(); ++i) {
    for (std::size_t j = i + 1; j < peaks.size(); ++j) {
      const double distance = (point_of(scan, peaks[j]) - point_of(scan, peaks[i])).norm();
      if (distance < search.min_strip_distance_m || distance > search.max_strip_distance_m) continue;
      const int beams_between = peaks[j] - peaks[i] - 1;
      const auto on = points_on_chord(scan, peaks[i], peaks[j], search.max_range_step_m);
      if (static_cast<double>(beams_between - static_cast<int>(on.size())) > search.max_outlier_fraction * beams_between) {
        continue;
      }
      const double strength =
          std::min(scan.intensities[static_cast<std::size_t>(peaks[i])], scan.intensities[static_cast<std::size_t>(peaks[j])]);
      if (strength > best_strength) {
        best_strength = strength;
        best = std::pair{peaks[i], peaks[j]};
      }
    }
  }
  if (!best) {
    why_not = "no two peaks lie on one surface at the distance of the target's legs";
    return std::nullopt;
  }
  LaserTargetFeatures f;
  f.r0 = best->first;
  f.r1 = best->second;
  const std::vector<Vec3> between = points_on_chord(scan, f.r0, f.r1, search.max_range_step_m);
  if (between.size() < 3) {
    why_not = "fewer than three points between the peaks";
    return std::nullopt;
  }
  f.line = regression_line(between);
  f.line_rms_m = line_rms(f.line, between);
  if (f.line_rms_m > search.max_line_rms_m) {
    why_not = "the points between the peaks do not lie on a line (rms " + std::to_string(f.line_rms_m) + " m)";
    return std::nullopt;
  }
  f.incidence_deg = std::asin(std::min(1.0, std::abs(f.line.m0.normalized().dot(f.line.n)))) * 180.0 / std::numbers::pi;
  if (f.incidence_deg > search.max_incidence_deg) {
    why_not = "degenerate view: the beams meet the target at " + std::to_string(f.incidence_deg) + " deg incidence (at most " +
              std::to_string(search.max_incidence_deg) + " deg)";
    return std::nullopt;
  }
  f.d0 = flank(scan, f.r0, -1, search.max_range_step_m);
  f.d1 = flank(scan, f.r1, +1, search.max_range_step_m);
  f.U0 = point_of(scan, f.r0);
  f.U1 = point_of(scan, f.r1);
  if (search.ef_rule == EfRule::beam_on_line) {
    f.E = beam_meeting_line(f.line, f.U0);
    f.F = beam_meeting_line(f.line, f.U1);
  } else {
    f.E = projection_onto_line(f.line.m0, f.line.n, f.U0);
    f.F = projection_onto_line(f.line.m0, f.line.n, f.U1);
  }
  return f;
}

}  // namespace fovx
