#pragma once
// The edge-hit experiment of §3.1.3 (Figs. 3.4–3.6) on simulated scans of upright plates, as in
// fixtures/scenarios/extent.json: how wide each plate looks by its range flanks (D0–D1, the first and
// last beam on it) and by its intensities (U0–U1, the outermost beams still near the centre's
// intensity). First-echo evaluation bloats the range-based width, the more the higher the remission.

#include <string>
#include <vector>

#include "fovx/sim/scenario.hpp"

namespace fovx::sim {

/// One plate in one scan.
struct ExtentMeasurement {
  std::string material;         ///< the plate's material: its name in the scene
  double distance_m = 0.0;      ///< of the plate's plane from the laser's origin
  double true_width_m = 0.0;    ///< 2·|half_u|, the plate's horizontal extent
  double by_range_m = 0.0;      ///< d(D0, D1)
  double by_intensity_m = 0.0;  ///< d(U0, U1)
};

/// Every patch of the scene in every scan (the stations are static: the first beam's pose holds for
/// the scan). The plate's beams are the run, around the beam nearest its centre, of points within
/// 0.3 m of its plane; U0, U1 the outermost of them that reach half the mean intensity of the run's
/// middle third — on a plate seen at up to ±14° the centre's intensity itself falls by some 10 %
/// towards the sides, so a criterion near the average would mistake that fall for the edge. A plate
/// whose centre beam misses it is left out.
std::vector<ExtentMeasurement> extent_measurements(const Scenario& prepared, const std::vector<SimulatedScan>& scans);

}  // namespace fovx::sim
