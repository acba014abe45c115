#pragma once
// What a fused run reads and derives before it maps: the dataset, its scans as rays, the navigation, the
// map's cell and free-marking approach, the laser's model and the points' parameters. `fovx map --fusion`,
// `fovx validate` and the validation run (pipeline/validation_run.hpp) start from it; the command line
// builds it from a request (cli/fusion_request.hpp).

#include <optional>
#include <vector>

#include "fovx/dataset/dataset.hpp"
#include "fovx/map/free_marking_approaches.hpp"
#include "fovx/pipeline/dataset_fusion.hpp"
#include "fovx/pipeline/dataset_rays.hpp"

namespace fovx {

struct FusionRunInputs {
  dataset::Dataset data;
  std::optional<NavigationHistory> navigation;
  RayCounts rays;
  std::vector<ScanRays> scans;
  double resolution_m = 0.5;                            ///< the map's cell d_m (§3.2.5), also the sampling's (ERR-4.20)
  ApproachParameters approach = approach_preset("C4");  ///< the maps' free marking, also the points' rule's tolerances
  InverseSensorModel laser;
  SnapshotParameters snapshot;
  FusionModelParameters model;
  int buffered_scans = 9;

  DatasetFusionInputs inputs() const;
  /// The laser's model and the points' parameters.
  FusedMapParameters setting() const { return FusedMapParameters{laser, model}; }
  /// The duration of the scans, first start to last end.
  double data_duration_s() const;
};

/// The frames' images of data, each read from its file and checked as the dataset check checks it
/// (dataset/frame_image.hpp): a FileError naming the file that cannot be read or is no frame of the
/// manifest's camera. data must outlive the source.
FrameImageSource checked_frame_images(const dataset::Dataset& data);

}  // namespace fovx
