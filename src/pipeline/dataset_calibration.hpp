#pragma once
// The calibration of a recorded or simulated calibration dataset (§3.1.5): every scan paired with the
// frame nearest in time, the target found in both (ALG-target-laser-features, ALG-target-image-corners),
// the legs paired with E and F by the data and T_c_from_l solved from the views (ALG-leg-pairing,
// ALG-calibration-solver), starting at the manifest's mounting.

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fovx/calibration/extrinsic_solver.hpp"
#include "fovx/calibration/image_target.hpp"
#include "fovx/calibration/laser_target.hpp"
#include "fovx/calibration/leg_pairing.hpp"
#include "fovx/dataset/dataset.hpp"

namespace fovx {

/// What became of one scan–frame pair.
struct CalibrationPair {
  int scan = 0;
  int frame = -1;                       ///< −1: no frame within max_pair_gap_s
  std::optional<CalibrationView> view;  ///< labelled as the solver used it: a the apex, E on ab, F on ac
  std::string why_not;                  ///< empty when the view is used
  std::string legs_relabelled;          ///< how the data's pairing differs from the upright guess; empty if not
};

struct DatasetCalibration {
  std::vector<CalibrationPair> pairs;
  std::optional<CalibrationResult> result;  ///< empty when fewer than 6 views were found
  std::string why_not;
  int rounds = 0;  ///< of leg pairing and solving (ALG-leg-pairing)
  bool pairing_stable = false;
};

struct DatasetCalibrationOptions {
  double max_pair_gap_s = 0.5;  ///< a scan and a frame further apart in time are not a pair
  TargetSearch laser;
  CornerSearch image;
  LegPairingOptions pairing;
};

/// images[k] is the CV_8UC1 image of data.frames[k].
DatasetCalibration calibrate_dataset(const dataset::Dataset& data, const std::vector<cv::Mat>& images,
                                     const DatasetCalibrationOptions& options = {});

}  // namespace fovx
