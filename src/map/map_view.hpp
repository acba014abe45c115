#pragma once
// Pictures of an OcTree like Figs. 3.15–3.18: occupied cells seen from above and from the side, coloured by
// their occupancy probability, on metre axes with a scale bar.

#include <octomap/OcTree.h>
#include <opencv2/core.hpp>

namespace fovx {

/// OpenCV's JET colour map at share ∈ [0, 1] (clamped): blue at 0, red at 1, from a table made once.
cv::Vec3b jet_colour(double share);

/// How the occupied cells are coloured: by p, or all in one colour when the tree holds no probabilities (a .bt
/// read back has every occupied leaf at the upper clamping bound).
enum class ViewColouring { by_probability, occupied_only };

/// The step between a metre axis's ticks: the smallest 1, 2 or 5 × 10^k m whose length at scale_px_per_m is at
/// least min_px pixels. Both arguments finite and > 0.
double axis_step_m(double scale_px_per_m, double min_px);

/// Top view (north up, east right) above a side view (north to the right, up), each occupied leaf drawn as its
/// footprint in a colour from p = 0.5 (blue) to p = 1 (red) or in one colour, the highest (top view) or the
/// easternmost (side view) in front; each view on axes in metres of o, with a legend and a scale bar. An empty
/// map gives a picture saying so.
cv::Mat occupancy_views(const octomap::OcTree& map, ViewColouring colouring = ViewColouring::by_probability);

}  // namespace fovx
