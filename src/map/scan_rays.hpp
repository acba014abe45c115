#pragma once
// The laser rays of one scan in o, each with what the latest-scan logic and the pseudo-measurements of
// chapter 4 need besides its two end points: when it was measured, its range and its beam.

#include <vector>

#include "fovx/geometry/types.hpp"

namespace fovx {

/// One beam: from the laser's position at its own time (EQ-2.20) to its measured point.
struct LaserRay {
  Vec3 origin_o = Vec3::Zero();
  Vec3 end_o = Vec3::Zero();
  double t_s = 0.0;      ///< measurement time
  double range_m = 0.0;  ///< the reading
  int beam = 0;          ///< index within the scan
};

/// The finite readings of one scan as rays, in beam order.
struct ScanRays {
  int scan = 0;  ///< index within the dataset
  std::vector<LaserRay> rays;
  double t_end_s = 0.0;  ///< when its last beam was measured, finite reading or not: the scan is complete
};

}  // namespace fovx
