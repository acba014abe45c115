#pragma once
// Pictures of an OcTree like Figs. 3.15–3.18: occupied cells seen from above and from the side,
// coloured by their occupancy probability.

#include <octomap/OcTree.h>
#include <opencv2/core.hpp>

namespace fovx {

/// OpenCV's JET colour map at share ∈ [0, 1] (clamped): blue at 0, red at 1, from a table made once.
cv::Vec3b jet_colour(double share);

/// Top view (north up, east right) above a side view (north to the right, up), each occupied leaf
/// drawn as its footprint in a colour from p = 0.5 (blue) to p = 1 (red), the highest (top view) or
/// the easternmost (side view) in front; with a legend. An empty map gives a picture saying so.
cv::Mat occupancy_views(const octomap::OcTree& map);

}  // namespace fovx
