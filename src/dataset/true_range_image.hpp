#pragma once
// truth/range/ of a simulated dataset (docs/dataset.md): for every camera frame, the range along each
// pixel's ray to the first true surface, as a 16-bit PNG in centimetres (0: no surface within the
// camera simulator's maximum range).

#include <filesystem>
#include <opencv2/core.hpp>

namespace fovx::dataset {

inline constexpr double kTrueRangeUnitM = 0.01;

/// truth/range/<frame_image_name(index)>, relative to the dataset directory.
std::filesystem::path true_range_image_path(int frame_index);

/// CV_32F metres (NaN: nothing) → CV_16U centimetres, rounded; ranges ≥ 655.35 m are an InvalidArgument
/// naming range_m.
cv::Mat true_range_png(const cv::Mat& range_m);

/// Writes the PNG; FileError naming the file when it cannot be written.
void write_true_range_image(const std::filesystem::path& file, const cv::Mat& range_m);

/// Reads truth/range/ of a frame as CV_32F metres (NaN: nothing); FileError naming the file when it is
/// missing, unreadable or not a 16-bit single-channel image of width × height.
cv::Mat read_true_range_image(const std::filesystem::path& file, int width_px, int height_px);

}  // namespace fovx::dataset
