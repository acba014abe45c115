#pragma once
// The snapshot measured against the truth (beyond the dissertation, which had none): the range image of
// its polygons, and per pixel the error against the true range image of the simulator.

#include <opencv2/core.hpp>
#include <vector>

#include "fovx/fusion/polygon_backprojection.hpp"

namespace fovx {

/// CV_32F of the full-resolution image: per pixel the range to the nearest polygon its ray belongs to
/// (ALG-polygon-backprojection) within max_range_m, NaN where there is none.
cv::Mat polygon_range_image(const std::vector<SurfacePolygon>& polygons, const PixelGrid& grid, int width_px, int height_px,
                            double max_range_m);

/// Absolute range errors in bins of 1 mm up to 100 m (and one bin beyond), for quantiles over many images.
class RangeErrorHistogram {
public:
  void add(double error_m);
  void add(const RangeErrorHistogram& other);
  long long count() const { return count_; }
  /// The upper edge of the bin holding the q-quantile (q ∈ [0, 1]); NaN when empty, +inf beyond 100 m.
  double quantile_m(double q) const;
  /// The share of errors ≤ limit_m (limit on a bin edge), NaN when empty.
  double share_within(double limit_m) const;

private:
  std::vector<long long> bins_ = std::vector<long long>(100001, 0);
  long long count_ = 0;
};

struct RangeComparison {
  long long pixels = 0;                ///< of the image
  long long covered = 0;               ///< with an approximated range
  long long covered_beyond_laser = 0;  ///< of those, outside the laser's reach
  long long against_sky = 0;           ///< covered where the truth has no surface
  RangeErrorHistogram errors;          ///< |approximated − true| where both exist
};

/// Compares the range images (CV_32F, NaN: none); laser_reach (CV_8U, non-zero: reached) marks the pixels
/// the buffered laser points themselves cover. Sizes must agree (InvalidArgument naming the argument).
RangeComparison compare_ranges(const cv::Mat& approximated_m, const cv::Mat& true_m, const cv::Mat& laser_reach);

}  // namespace fovx
