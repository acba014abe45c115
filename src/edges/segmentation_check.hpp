#pragma once
// spec: EQ-2.39 (spec/2.4-segmentation.md) — the three requirements of a segmentation.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace fovx {

/// A segmentation of an image: each segment is a list of pixel positions (x = u, y = v).
using Segments = std::vector<std::vector<cv::Point>>;

/// What eq. 2.39 demands and what a segmentation violates; empty lists mean it holds.
struct SegmentationCheck {
  std::vector<cv::Point> unassigned;   ///< complete: every pixel of B lies in some segment
  std::vector<cv::Point> overlapping;  ///< disjoint: no pixel lies in two segments
  std::vector<int> disconnected;       ///< connected: each segment is one 4-connected region
  std::vector<cv::Point> outside;      ///< pixels listed outside the image
  bool holds() const { return unassigned.empty() && overlapping.empty() && disconnected.empty() && outside.empty(); }
};

/// Checks the segments of an image of the given size against eq. 2.39 (4-neighbourhood).
/// spec: EQ-2.39
SegmentationCheck check_segmentation(const Segments& segments, cv::Size image_size);

}  // namespace fovx
