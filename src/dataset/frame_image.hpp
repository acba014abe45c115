#pragma once
// A camera frame's image as the dataset format requires it (docs/dataset.md): 8-bit grey, of the size the
// manifest gives. The dataset check and every command that reads frames judge it by the same rule, so a
// command refuses the image the check would report instead of converting it silently (a 16-bit or
// colour image would give "0 snapshots" and exit 0).

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

#include "fovx/sensors/camera.hpp"

namespace fovx::dataset {

/// Why an image, read unchanged from its file, is no frame of camera ("is not 8-bit grey"); "" when it is one.
std::string frame_image_problem(const cv::Mat& image, const Camera& camera);

/// The frame's CV_8UC1 image read from file; a FileError naming file when it cannot be read or is no
/// frame of camera.
cv::Mat read_frame_image(const std::filesystem::path& file, const Camera& camera);

}  // namespace fovx::dataset
