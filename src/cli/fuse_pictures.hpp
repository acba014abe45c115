#pragma once
// The pictures of `fovx fuse`, drawn like the dissertation's Figs. 4.29 and 4.30 on the full-resolution
// camera image, and the range-error image of the truth comparison.

#include <opencv2/core.hpp>

#include "fovx/fusion/snapshot.hpp"

namespace fovx::cli {

/// Fig. 4.29a: the projected tail scan in red, the edge pixels found above (U) in blue, below (D) in green.
cv::Mat scan_and_edges_picture(const cv::Mat& grey, const Snapshot& snapshot);

/// Fig. 4.29b: the trapezoidal segments, yellow with a plane, grey when removed.
cv::Mat trapezoids_picture(const cv::Mat& grey, const Snapshot& snapshot);

/// Fig. 4.30a: every buffered scan projected, the tail red, older scans fading to yellow.
cv::Mat buffer_picture(const cv::Mat& grey, const Snapshot& snapshot);

/// Fig. 4.30b: the range image of the polygons, grey by range (near bright), black where there is none,
/// with a colour bar in metres up to max_range_m.
cv::Mat range_picture(const cv::Mat& range_m, double max_range_m);

/// |approximated − true| coloured (JET) up to max_error_m, black without approximation, magenta where the
/// truth has no surface; with a colour bar in metres.
cv::Mat range_error_picture(const cv::Mat& approximated_m, const cv::Mat& true_m, double max_error_m);

}  // namespace fovx::cli
