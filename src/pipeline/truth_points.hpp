#pragma once
// spec: ALG-validation-trees (spec/4.6-validation.md) — §4.6.2: the simulator's truth read from a dataset,
// for the signals the maps are tested against: the ground hits for E_G and the true points of the laser's
// beams. The cells made of them are validation/validation_trees.hpp's.

#include <vector>

#include "fovx/dataset/dataset.hpp"
#include "fovx/geometry/types.hpp"
#include "fovx/map/scan_rays.hpp"
#include "fovx/sim/scene.hpp"

namespace fovx {

/// Which true points lie on the ground: within tolerance_m (vertically) of one of the scene's grounds,
/// flat or with relief.
struct GroundSelection {
  std::vector<sim::GroundPlane> grounds;
  double tolerance_m = 0.01;
};

/// The measured laser hits (the rays' ends) whose beam's true point lies on a ground, in scan and beam
/// order: the print's hand-picked ground hits, picked by the truth. Rays without a truth beam are left out.
/// spec: ALG-validation-trees
std::vector<Vec3> ground_hits_o(const dataset::Dataset& data, const std::vector<ScanRays>& scans, const GroundSelection& ground);

/// The true points of the laser's beams with a true range up to max_range_m, whatever they read.
std::vector<Vec3> laser_true_points_o(const dataset::Dataset& data, double max_range_m);

}  // namespace fovx
