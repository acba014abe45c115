#pragma once
// spec: EQ-2.20, EQ-3.4, EQ-3.5 (spec/3.2-free-marking.md) — laser-only mapping of a dataset directory
// while it is read: each scan becomes rays (EQ-2.20), with the navigation solutions read alongside, and
// goes into the map (§3.2) as soon as its row is checked; the truth's surface points become cells as
// their rows are read. Memory then grows with the mapped space (tree, surface cells) and by one bit per
// beam for the truth, not with the readings, rays and navigation of the whole flight.

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/map/free_marking_approaches.hpp"
#include "fovx/map/map_measures.hpp"
#include "fovx/pipeline/dataset_rays.hpp"

namespace fovx {

struct DatasetMappingParameters {
  double resolution_m = 0.5;
  ApproachParameters approach;
  InverseSensorModel model;
  bool clamping = true;
};

struct MappedDataset {
  std::unique_ptr<octomap::OcTree> map;  ///< at resolution_m; null when no scan could be read
  MapStatistics statistics;
  RayCounts rays;
  std::size_t tree_memory_bytes = 0;  ///< of the tree the mapper built (A: the finer one)
  double mapping_time_s = 0.0;        ///< inside the mapper only: reading and ray making excluded
  double data_duration_s = 0.0;       ///< first scan's start to last scan's end of period
  std::optional<HoleCounts> holes;    ///< with truth
};

/// Maps the dataset in directory while reading it; report receives what read_dataset's check finds
/// (the caller decides whether a map of a damaged dataset may be used). scan_mapped is told the number
/// of scans mapped after each one.
MappedDataset map_dataset_while_reading(const std::filesystem::path& directory, const DatasetMappingParameters& setup,
                                        dataset::DatasetReport& report,
                                        const std::function<void(long long scans_mapped)>& scan_mapped = {});

}  // namespace fovx
