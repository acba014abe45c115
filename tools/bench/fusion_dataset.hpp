#pragma once
// What the fusion benchmarks read of a dataset: the dataset, its navigation, its scans as rays and its
// images decoded up front (on the UAV frames arrive as pixels, not PNG files).

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <vector>

#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/pipeline/dataset_rays.hpp"

namespace fovx::bench {

struct FusionDataset {
  dataset::Dataset data;
  std::optional<NavigationHistory> navigation;
  std::vector<ScanRays> scans;
  std::vector<cv::Mat> images;  ///< images[k] of data.frames[k]
};

/// The dataset at dir, or nullopt after a message naming program when it lacks scans, frames or navigation.
inline std::optional<FusionDataset> fusion_dataset(const std::filesystem::path& dir, const char* program) {
  dataset::DatasetReport report;
  FusionDataset d{dataset::read_dataset(dir, report), std::nullopt, {}, {}};
  d.navigation = navigation_history(d.data);
  if (!report.ok() || !d.navigation || d.data.scans.empty() || d.data.frames.empty()) {
    std::fprintf(stderr, "%s: %s: not a dataset with scans, frames and navigation\n", program, dir.c_str());
    return std::nullopt;
  }
  RayCounts counts;
  d.scans = dataset_scan_rays(d.data, counts);
  for (const dataset::CameraFrame& f : d.data.frames) d.images.push_back(cv::imread(f.image.string(), cv::IMREAD_GRAYSCALE));
  return d;
}

}  // namespace fovx::bench
