#pragma once
// spec: EQ-2.20 — a dataset's laser scans as rays in o: every beam from the laser's position at its own
// time to its point, both moved with the navigation solution extrapolated to that time (EQ-2.13).

#include <vector>

#include <optional>
#include <utility>

#include "fovx/dataset/dataset.hpp"
#include "fovx/geometry/frame_transform.hpp"
#include "fovx/geometry/navigation_history.hpp"
#include "fovx/map/scan_rays.hpp"

namespace fovx {

/// What happened to the readings: used as rays, or skipped by kind (REP-117 codes, no navigation yet).
struct RayCounts {
  long long used = 0;
  long long no_echo = 0;            ///< +inf: nothing within range (not inserted; see docs/mapping.md)
  long long too_close = 0;          ///< −inf
  long long invalid = 0;            ///< nan
  long long before_navigation = 0;  ///< measured before the first navigation solution's validity
};

/// The dataset's navigation solutions with their publication times, checked once; nullopt without any.
std::optional<NavigationHistory> navigation_history(const dataset::Dataset& data);

/// The rays of a dataset's scans, one scan at a time: the manifest's mounting (T_b_from_c·T_c_from_l)
/// and the navigation solution valid last before each beam (an offline map may use solutions published
/// after the beam). Needs the manifest and the navigation only, so scans may come as they are read.
class ScanRayMaker {
public:
  /// With data's navigation (none when data holds no solution: a stream brings its own to rays_with).
  explicit ScanRayMaker(const dataset::Dataset& data);
  ScanRays rays_of(const dataset::LaserScan& scan, RayCounts& counts) const;

  /// The same with navigation serving every beam of scan as the whole history would (a
  /// NavigationWindow's), and the time of the recording's first solution.
  ScanRays rays_with(const dataset::LaserScan& scan, const NavigationHistory* navigation, double first_solution_s, RayCounts& counts) const;

  /// The times of scan's first and last beam.
  static std::pair<double, double> beam_time_span_s(const dataset::LaserScan& scan);

private:
  dataset::LaserDescription laser_;
  std::optional<NavigationHistory> navigation_;
  Transform<frame::b, frame::l> T_b_from_l_;
};

/// One ScanRays per scan, as ScanRayMaker makes them.
std::vector<ScanRays> dataset_scan_rays(const dataset::Dataset& data, RayCounts& counts);

/// Refuses a scan whose rays leave an OcTree of cells resolution_m (±32 768 cells about o), before it is
/// mapped: a std::runtime_error whose message names directory's laser/scans.csv and the scan's row
/// ("file:line: …"), where the map would name only its own argument. A scan time far from the
/// navigation's puts its rays there by extrapolation.
void require_scan_inside_tree(const ScanRays& rays, const dataset::LaserScan& scan, const std::filesystem::path& directory,
                              double resolution_m);

/// The true surface point of one beam's central ray (true pose, true mounting of truth, true range), in
/// o; nullopt with an infinite true range or a beam the laser does not have.
std::optional<Vec3> true_hit_point_o(const dataset::LaserDescription& laser, const dataset::Truth& truth, const dataset::BeamTruth& beam);

/// The same with the dataset's laser and truth; nullopt without truth.
std::optional<Vec3> true_hit_point_o(const dataset::Dataset& data, const dataset::BeamTruth& beam);

/// The true surface points the laser hit (truth/: true pose, true mounting, true range of each beam
/// with a finite reading), in o. Empty without truth.
std::vector<Vec3> true_hit_points_o(const dataset::Dataset& data);

}  // namespace fovx
