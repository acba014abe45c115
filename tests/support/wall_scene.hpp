#pragma once
// The scenes of the snapshot tests: a band painted across a wall (or a box's corner) 10 m in front of
// an ideal camera at the origin of o = c, seen by scan lines of the laser, noise-free.

#include <functional>
#include <opencv2/core.hpp>
#include <optional>

#include "fovx/map/scan_rays.hpp"

namespace fovx::test {

// The edge image of the band: edges on rows 40 and 200 of the 320 × 240 image, and optionally a
// vertical edge (a box's corner) in one column between them.
inline cv::Mat band_edges(std::optional<int> vertical_column = std::nullopt) {
  cv::Mat edges(240, 320, CV_8UC1, cv::Scalar(0));
  edges.row(40).setTo(255);
  edges.row(200).setTo(255);
  if (vertical_column) edges(cv::Rect(*vertical_column, 40, 1, 161)).setTo(255);
  return edges;
}

// One scan line at height y_c on the surface depth(x): points every 2 cm for x in [−6, 6], in c (= o),
// complete at 0.1·index s.
inline ScanRays scan_on(int index, double y_c, const std::function<double(double)>& depth) {
  ScanRays scan{index, {}, 0.1 * index};
  int beam = 0;
  for (double x = -6.0; x <= 6.0; x += 0.02) {
    const Vec3 p(x, y_c, depth(x));
    scan.rays.push_back(LaserRay{Vec3::Zero(), p, 0.1 * index, p.norm(), beam++});
  }
  return scan;
}

inline double wall(double) { return 10.0; }
inline double box_corner(double x) { return 10.0 + 0.5 * std::abs(x); }

}  // namespace fovx::test
