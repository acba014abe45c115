#include "fovx/dataset/true_range_image.hpp"

#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "fovx/core/file_error.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/dataset/dataset_writer.hpp"

namespace fovx::dataset {

std::filesystem::path true_range_image_path(int frame_index) {
  return std::filesystem::path("truth") / "range" / frame_image_name(frame_index);
}

cv::Mat true_range_png(const cv::Mat& range_m) {
  cv::Mat png(range_m.rows, range_m.cols, CV_16UC1);
  for (int v = 0; v < range_m.rows; ++v) {
    const float* in = range_m.ptr<float>(v);
    auto* out = png.ptr<std::uint16_t>(v);
    for (int u = 0; u < range_m.cols; ++u) {
      if (std::isnan(in[u])) {
        out[u] = 0;
        continue;
      }
      // Checked before rounding: lround of an infinite range is undefined.
      if (!(in[u] > 0.0f) || !(in[u] / kTrueRangeUnitM < 65535.5)) {
        throw InvalidArgument("range_m", "must lie in (0, 655.35] m or be NaN");
      }
      out[u] = static_cast<std::uint16_t>(std::max(1L, std::lround(in[u] / kTrueRangeUnitM)));
    }
  }
  return png;
}

void write_true_range_image(const std::filesystem::path& file, const cv::Mat& range_m) {
  std::filesystem::create_directories(file.parent_path());
  if (!cv::imwrite(file.string(), true_range_png(range_m))) throw FileError(file, 0, "", "cannot be written");
}

cv::Mat read_true_range_image(const std::filesystem::path& file, int width_px, int height_px) {
  if (!std::filesystem::exists(file)) throw FileError(file, 0, "", "is missing (simulate the dataset again to get truth/range/)");
  const cv::Mat png = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  if (png.empty()) throw FileError(file, 0, "", "cannot be read as an image");
  if (png.type() != CV_16UC1 || png.cols != width_px || png.rows != height_px) {
    throw FileError(file, 0, "", "must be a 16-bit grey PNG of " + std::to_string(width_px) + " × " + std::to_string(height_px));
  }
  cv::Mat range(png.rows, png.cols, CV_32FC1);
  for (int v = 0; v < png.rows; ++v) {
    const auto* in = png.ptr<std::uint16_t>(v);
    float* out = range.ptr<float>(v);
    for (int u = 0; u < png.cols; ++u) out[u] = in[u] == 0 ? NAN : static_cast<float>(in[u] * kTrueRangeUnitM);
  }
  return range;
}

}  // namespace fovx::dataset
