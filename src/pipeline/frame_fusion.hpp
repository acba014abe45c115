#pragma once
// One camera frame of a dataset fused as `fovx fuse` shows it: its snapshot (§4.3.2–4.4, composed by
// pipeline/dataset_fusion.hpp), the range image of its polygons and, with a truth, their comparison with
// the true ranges (fusion/range_comparison.hpp, beyond the dissertation); and the totals of a run over
// every frame.

#include <map>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "fovx/fusion/range_comparison.hpp"
#include "fovx/pipeline/dataset_fusion.hpp"
#include "fovx/pipeline/dataset_rays.hpp"

namespace fovx {

/// What every frame of a dataset is fused from.
struct FrameFusionInputs {
  const dataset::Dataset& data;
  RayCounts readings;  ///< what the laser's readings gave as rays
  DatasetFusionInputs inputs;
  PixelGrid grid;  ///< of the manifest's camera
};

struct FusedFrame {
  int frame = 0;
  double t_c_s = 0.0;
  ExposureStatus status = ExposureStatus::no_scan;
  cv::Mat grey;       ///< the frame's image as read
  Snapshot snapshot;  ///< set unless unusable_image or no_navigation
  Transform<frame::o, frame::c> T_o_from_c;
  cv::Mat range_m;       ///< the polygons' range image (CV_32F, NaN: none); empty unless a snapshot was made
  cv::Mat true_range_m;  ///< with a truth: the true range image
  std::optional<RangeComparison> truth;
};

/// The pixels the buffered laser points themselves cover: a disc of radius_px about each projected
/// point, at full resolution (CV_8U, 255: reached), the mask compare_ranges takes. fused_frame's radius
/// is one edge-image pixel about each point.
constexpr int kLaserReachRadiusPx = 2;
cv::Mat laser_reach_mask(const ProjectedBuffer& projected, int width_px, int height_px, int radius_px);

/// One frame fused: its image read (a FileError naming an unreadable one), its snapshot, and for a made
/// snapshot its range image and, with a truth, the comparison with the true ranges.
FusedFrame fused_frame(const FrameFusionInputs& f, const dataset::CameraFrame& frame);

/// The frames of a run by status and their comparisons summed.
struct FrameTotals {
  std::map<std::string, int> status;  ///< by exposure_status_name
  RangeComparison truth;
};
void add_to(FrameTotals& totals, const FusedFrame& r);

}  // namespace fovx
