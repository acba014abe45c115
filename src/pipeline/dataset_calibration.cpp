#include "fovx/pipeline/dataset_calibration.hpp"

#include <cmath>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/sensors/camera_model.hpp"

namespace fovx {
namespace {

int nearest_frame(const dataset::Dataset& data, double t_s, double max_gap_s) {
  int best = -1;
  double gap = max_gap_s;
  for (std::size_t k = 0; k < data.frames.size(); ++k) {
    const double d = std::abs(data.frames[k].t_exposure_s - t_s);
    if (d <= gap) {
      gap = d;
      best = static_cast<int>(k);
    }
  }
  return best;
}

CalibrationPair pair_of(const dataset::Dataset& data, const std::vector<cv::Mat>& images, std::size_t k,
                        const DatasetCalibrationOptions& options) {
  const dataset::LaserScan& scan = data.scans[k];
  CalibrationPair pair;
  pair.scan = scan.index;
  pair.frame = nearest_frame(data, scan.t_start_s, options.max_pair_gap_s);
  if (pair.frame < 0) {
    pair.why_not = "no camera frame within " + std::to_string(options.max_pair_gap_s) + " s";
    return pair;
  }
  const TargetScan target_scan{scan.ranges_m, scan.intensities, data.manifest.laser.first_beam_angle_rad,
                               data.manifest.laser.angular_step_rad};
  std::string why;
  const auto laser = laser_target_features(target_scan, options.laser, why);
  if (!laser) {
    pair.why_not = "laser: " + why;
    return pair;
  }
  const auto& camera = data.manifest.camera;
  const auto corners = image_target_corners(images[static_cast<std::size_t>(pair.frame)], camera.distortion_px(),
                                            camera.principal_point_px(), options.image, why);
  if (!corners) {
    pair.why_not = "image: " + why;
    return pair;
  }
  pair.view = CalibrationView{corners->a_px, corners->b_px, corners->c_px, laser->E, laser->F};
  return pair;
}

// The image corners were labelled for an upright camera and the apex above the scan (image_target_corners):
// a the top, b the left, c the right corner.
std::string relabelling_of(const LegPairing& pairing) {
  if (!pairing.relabelled()) return {};
  static const char* const kCorner[] = {"top", "left", "right"};
  return std::string("the apex is the ") + kCorner[pairing.apex] + " corner and E lies on its leg to the " + kCorner[pairing.e_leg_end] +
         " corner";
}

}  // namespace

DatasetCalibration calibrate_dataset(const dataset::Dataset& data, const std::vector<cv::Mat>& images,
                                     const DatasetCalibrationOptions& options) {
  if (images.size() != data.frames.size()) throw InvalidArgument("images", "needs one image per frame");
  DatasetCalibration out;
  std::vector<CalibrationView> views;
  std::vector<std::size_t> pair_of_view;
  for (std::size_t k = 0; k < data.scans.size(); ++k) {
    out.pairs.push_back(pair_of(data, images, k, options));
    if (!out.pairs.back().view) continue;
    views.push_back(*out.pairs.back().view);
    pair_of_view.push_back(k);
  }
  if (views.size() < 6) {
    out.why_not = "only " + std::to_string(views.size()) + " views with the target in both sensors; 6 are needed";
    return out;
  }
  const PairedCalibration paired =
      solve_with_paired_legs(views, data.manifest.camera.camera_matrix(), data.manifest.T_c_from_l, options.pairing);
  for (std::size_t i = 0; i < views.size(); ++i) {
    CalibrationPair& pair = out.pairs[pair_of_view[i]];
    const PairedViewOutcome& outcome = paired.views[i];
    if (outcome.pairing) {
      pair.view = outcome.pairing->view;
      pair.legs_relabelled = relabelling_of(*outcome.pairing);
    }
    if (!outcome.used) {
      pair.view.reset();
      pair.why_not = "pairing: " + outcome.why_not;
    }
  }
  out.result = paired.result;
  out.why_not = paired.why_not;
  out.rounds = paired.rounds;
  out.pairing_stable = paired.pairing_stable;
  return out;
}

}  // namespace fovx
