#include "calibration/dataset_calibration.hpp"

#include <cmath>

#include "core/invalid_argument.hpp"
#include "sensors/camera_model.hpp"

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
  const DistortionCoefficients distortion = distortion_from_opencv(camera.distortion, camera.fx_px);
  const auto corners = image_target_corners(images[static_cast<std::size_t>(pair.frame)], distortion,
                                            Vec2(camera.cx_px, camera.cy_px), options.image, why);
  if (!corners) {
    pair.why_not = "image: " + why;
    return pair;
  }
  pair.view = CalibrationView{corners->a_px, corners->b_px, corners->c_px, laser->E, laser->F};
  return pair;
}

}  // namespace

DatasetCalibration calibrate_dataset(const dataset::Dataset& data, const std::vector<cv::Mat>& images,
                                     const DatasetCalibrationOptions& options) {
  if (images.size() != data.frames.size()) throw InvalidArgument("images", "needs one image per frame");
  DatasetCalibration out;
  std::vector<CalibrationView> views;
  for (std::size_t k = 0; k < data.scans.size(); ++k) {
    out.pairs.push_back(pair_of(data, images, k, options));
    if (out.pairs.back().view) views.push_back(*out.pairs.back().view);
  }
  if (views.size() < 6) {
    out.why_not = "only " + std::to_string(views.size()) + " views with the target in both sensors; 6 are needed";
    return out;
  }
  out.result = solve_extrinsics(views, data.manifest.camera.camera_matrix(), data.manifest.T_c_from_l, options.solver);
  return out;
}

}  // namespace fovx
