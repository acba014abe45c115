#include "fovx/dataset/frame_image.hpp"

#include <opencv2/imgcodecs.hpp>

#include "fovx/core/file_error.hpp"

namespace fovx::dataset {

std::string frame_image_problem(const cv::Mat& image, const Camera& camera) {
  if (image.empty()) return "cannot be read as an image";
  if (image.type() != CV_8UC1) return "is not 8-bit grey";
  if (image.cols != camera.width_px || image.rows != camera.height_px) {
    return "is " + std::to_string(image.cols) + "×" + std::to_string(image.rows) + ", the manifest says " +
           std::to_string(camera.width_px) + "×" + std::to_string(camera.height_px);
  }
  return "";
}

cv::Mat read_frame_image(const std::filesystem::path& file, const Camera& camera) {
  cv::Mat image = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  const std::string problem = frame_image_problem(image, camera);
  if (!problem.empty()) throw FileError(file, 0, "", problem + " (fovx dataset check lists every such image)");
  return image;
}

}  // namespace fovx::dataset
