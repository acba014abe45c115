#pragma once
// spec: ALG-target-laser-features (spec/3.1-calibration.md) — the calibration target in one laser scan
// (§3.1.3–3.1.4): the reflector peaks R0, R1 in the intensities, the range flanks D0, D1, the points
// U0, U1, the regression line between the peaks and its points E, F (EQ-3.3).

#include <optional>
#include <string>
#include <vector>

#include "fovx/calibration/line_features.hpp"

namespace fovx {

/// One scan as the detector needs it: readings (REP-117 coded ranges) and each beam's angle in l.
struct TargetScan {
  std::vector<double> ranges_m;
  std::vector<double> intensities;
  double first_beam_angle_rad = 0.0;
  double angular_step_rad = 0.0;
};

/// How E and F are taken from U0, U1 and the line (ERR-3.5).
enum class EfRule {
  projection_onto_line,  ///< eq. 3.3 as printed: the feet of U0, U1 on the line (default)
  beam_on_line,          ///< where the beams of U0, U1 meet the line (ERR-3.5's better variant)
};

struct TargetSearch {
  double min_peak_intensity = 1000.0;  ///< an absolute floor; §3.1.5's "≈ 4000" is one example at 2-3 m
  double peak_to_median = 2.5;         ///< and, as I·r², the scan's median I·r² by this factor
  double min_strip_distance_m = 0.05;  ///< the two crossings of the legs are this far apart at least
  double max_strip_distance_m = 1.2;   ///< and at most (the target's base)
  double max_range_step_m = 0.1;       ///< a point this close to the chord between the peaks is on the target
  double max_outlier_fraction = 0.2;   ///< of the beams between the peaks, at most this many off it
  double max_line_rms_m = 0.03;        ///< the points between the peaks fit a line this well
  double max_incidence_deg = 75.0;     ///< beams meeting the line more obliquely: a degenerate view
  EfRule ef_rule = EfRule::projection_onto_line;
};

struct LaserTargetFeatures {
  int r0 = 0, r1 = 0;                         ///< beam indices of the reflector peaks, r0 < r1 (R0 left, R1 right)
  int d0 = 0, d1 = 0;                         ///< outermost beams of the run of ranges that holds both peaks (D0, D1)
  Vec3 U0 = Vec3::Zero(), U1 = Vec3::Zero();  ///< the points of beams r0 and r1, in l
  Line3 line;                                 ///< the regression line of the points strictly between the peaks
  Vec3 E = Vec3::Zero(), F = Vec3::Zero();    ///< U0 and U1 onto the line by the search's EfRule
  double line_rms_m = 0.0;
  double incidence_deg = 0.0;  ///< between the beam to the line's centre and the line's normal in the scan plane
};

/// The target's features, or nullopt with the reason in why_not (no two peaks, no pair that fits the
/// geometry, too few points between them, a poor line, a target hit at grazing incidence).
/// spec: ALG-target-laser-features
std::optional<LaserTargetFeatures> laser_target_features(const TargetScan& scan, const TargetSearch& search, std::string& why_not);

}  // namespace fovx
