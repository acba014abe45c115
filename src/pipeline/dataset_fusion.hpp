#pragma once
// The fusion of a recorded or simulated dataset: each exposure's snapshot (§4.4) from its image and the
// laser buffer, and the fused map OT_F (ALG-fused-integration) from every scan and every snapshot in
// time order. Images come from the caller, so that this file reads no file itself.

#include <functional>
#include <map>
#include <string>

#include "fovx/dataset/dataset.hpp"
#include "fovx/fusion/fused_integration.hpp"
#include "fovx/geometry/navigation_history.hpp"
#include "fovx/map/free_marking_approaches.hpp"

namespace fovx {

/// What every exposure of one dataset needs besides its image.
struct DatasetFusionInputs {
  const dataset::Dataset& data;
  const std::vector<ScanRays>& scans;  ///< dataset_scan_rays of data, ordered by t_end_s
  const NavigationHistory& navigation;
  Transform<frame::b, frame::c> T_b_from_c;
  SnapshotParameters snapshot;
  LaserBufferParameters buffer;
};

enum class ExposureStatus { made, no_scan, tail_too_short, unusable_image, no_navigation };

/// "made", "no_scan", "tail_too_short", "unusable_image", "no_navigation".
const char* exposure_status_name(ExposureStatus status);

struct ExposureSnapshot {
  ExposureStatus status = ExposureStatus::no_scan;
  Snapshot snapshot;  ///< set unless unusable_image or no_navigation
  Transform<frame::o, frame::c> T_o_from_c;
};

/// The snapshot of one exposure from its CV_8UC1 image: unusable_image when image_usability rejects it,
/// no_navigation without a solution for t_c, else make_snapshot of its Canny edges and the buffer at t_c.
ExposureSnapshot exposure_snapshot(const DatasetFusionInputs& inputs, const dataset::CameraFrame& frame, const cv::Mat& grey);

/// Where the time of fused mapping goes, in seconds.
struct FusionTimes {
  double laser_s = 0.0;        ///< the scans into the map (the bypass)
  double cooperative_s = 0.0;  ///< images, edges and snapshots
  double competitive_s = 0.0;  ///< sampling, the points' models and their rays into the map
};

struct FusedMapStatistics {
  std::map<std::string, long long> exposures;  ///< by exposure_status_name
  long long point_rays = 0;
  long long no_laser_distance = 0;
  long long outside_tree = 0;  ///< point rays left out: an end outside the map's OcTree (integrate_point_rays)
  long long directions = 0, no_polygon = 0, grazing = 0, far = 0;  ///< the sampling's counts, summed
  FusionTimes times;
};

/// The CV_8UC1 image of a frame.
using FrameImageSource = std::function<cv::Mat(const dataset::CameraFrame&)>;
/// Called after each exposure with what it gave and the map after it.
using ExposureObserver =
    std::function<void(const dataset::CameraFrame&, const ExposureSnapshot&, const SnapshotRays&, const OccupancyMap&)>;

/// Called after each scan with the scan and the map after it.
using ScanObserver = std::function<void(const ScanRays&, const OccupancyMap&)>;

/// What is called back during fusion; either may be empty.
struct FusionObservers {
  ExposureObserver after_exposure;
  ScanObserver after_scan;
};

/// The laser's model and the points' parameters of one fused map.
struct FusedMapParameters {
  InverseSensorModel laser;
  FusionModelParameters model;
};

/// Every scan into mapper (its approach, the laser-only map's rule) and every exposure's point rays into
/// mapper's map, in the order of fusion_events (ALG-fused-integration), calling the observers after each.
/// spec: ALG-fused-integration
FusedMapStatistics fuse_dataset_into_map(const DatasetFusionInputs& inputs, const FusedMapParameters& setting,
                                         const FrameImageSource& image_of, FreeMarkingMapper& mapper,
                                         const FusionObservers& observers = {});

}  // namespace fovx
