#pragma once
// What a fused run of the command line reads and derives before it maps: the dataset, its scans as rays,
// the navigation, the laser's model and the points' parameters of the request. `fovx map --fusion` and
// `fovx validate` start from it.

#include <iosfwd>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli/map_command.hpp"
#include "fusion/dataset_fusion.hpp"
#include "map/dataset_rays.hpp"

namespace fovx::cli {

struct FusionSetup {
  dataset::Dataset data;
  std::optional<NavigationHistory> navigation;
  RayCounts rays;
  std::vector<ScanRays> scans;
  InverseSensorModel laser;
  SnapshotParameters snapshot;
  FusionModelParameters model;
  int buffered_scans = 9;

  DatasetFusionInputs inputs() const;
  /// The laser's model and the points' parameters.
  FusedMapSetting setting() const { return FusedMapSetting{laser, model}; }
  /// The duration of the scans, first start to last end.
  double data_duration_s() const;
};

/// Reads request.dataset_dir (its problems to err) and checks the request's fusion parameters: a
/// FileError for a dataset without a directory, scans or navigation, an InvalidArgument naming the
/// parameter otherwise. Held by pointer: the inputs refer to it.
std::unique_ptr<FusionSetup> fusion_setup(const MapRequest& request, const std::string& command, std::ostream& err);

/// The parameters of a fused run and what its sampling counted, for the JSON summaries.
nlohmann::ordered_json fusion_json(const FusionRequest& request, const FusionModelParameters& parameters, const FusedMapStatistics& statistics);

/// The frames' images of data, each read from its file and checked as the dataset check checks it
/// (dataset/frame_image.hpp): a FileError naming the file that cannot be read or is no frame of the
/// manifest's camera. data must outlive the source.
FrameImageSource checked_frame_images(const dataset::Dataset& data);

}  // namespace fovx::cli
