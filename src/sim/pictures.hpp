#pragma once
// Pictures to check a scenario at a glance: one camera frame with the latest scan projected onto it,
// and a top view of the scene with the trajectory and the scan points (true poses, no noise model).

#include <filesystem>
#include <opencv2/core.hpp>
#include <vector>

#include "fovx/sim/scenario.hpp"

namespace fovx::sim {

/// The points in o of a scan's finite readings, moved with the true pose of each beam (EQ-2.20).
std::vector<Vec3> scan_points_o(const Scenario& scenario, const SimulatedScan& scan);

/// A colour copy of the grey image with the points drawn where the camera at T_o_from_c sees them.
cv::Mat image_with_points(const cv::Mat& grey, const Scenario& scenario, const Mat4& T_o_from_c, const std::vector<Vec3>& points_o);

/// North up, east right: the objects' footprints, the trajectory and the scan points.
cv::Mat top_view(const Scenario& scenario, const std::vector<Vec3>& trajectory_o, const std::vector<Vec3>& points_o);

/// Writes pictures/frame_NNNNNN_with_scan.png and pictures/top_view.png; returns their paths.
std::vector<std::filesystem::path> write_pictures(const Scenario& scenario, const std::vector<SimulatedScan>& scans,
                                                  const std::vector<double>& exposure_times_s, int frame,
                                                  const std::filesystem::path& directory);

}  // namespace fovx::sim
