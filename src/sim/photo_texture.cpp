#include "fovx/sim/photo_texture.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "fovx/core/file_error.hpp"

namespace fovx::sim {

PhotoTexture::PhotoTexture(const std::filesystem::path& file, double side_m) {
  const cv::Mat grey = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
  if (grey.empty()) throw FileError(file, 0, "", "cannot be read as an image");
  if (grey.type() != CV_8UC1) throw FileError(file, 0, "", "must be an 8-bit grey image");
  const int side = grey.cols;
  // At least 32 px: two levels of 16 blocks a side or more, the fewest a slope in log–log needs.
  if (grey.rows != side || side < 32 || (side & (side - 1)) != 0) {
    throw FileError(file, 0, "",
                    "must be square with a power of two of at least 32 px a side, not " + std::to_string(grey.cols) + " x " +
                        std::to_string(grey.rows));
  }
  texel_m_ = side_m / side;
  cv::Mat level;
  grey.convertTo(level, CV_64F);
  const double mean = cv::mean(level)[0];
  if (!(mean > 0.0)) throw FileError(file, 0, "", "is black: it has no relative grey level");
  // 2×2 means exactly, level by level: the means over blocks of 2^k texels.
  while (level.cols >= 16) {
    cv::Scalar m, sd;
    cv::meanStdDev(level, m, sd);
    if (!(sd[0] > 0.0)) throw FileError(file, 0, "", "is uniform at blocks of " + std::to_string(side / level.cols) + " px: no texture");
    log_sd_.push_back(std::log(sd[0] / mean));
    cv::resize(level, level, cv::Size(level.cols / 2, level.rows / 2), 0, 0, cv::INTER_AREA);
  }
}

double PhotoTexture::relative_sd(double footprint_m) const {
  const double k = std::log2(std::max(footprint_m / texel_m_, 1.0));
  const std::size_t last = log_sd_.size() - 1;
  const std::size_t lo = std::min(static_cast<std::size_t>(k), last - 1);
  const double a = k - static_cast<double>(lo);  // beyond the last level: the last slope, extended
  return std::exp(log_sd_[lo] + a * (log_sd_[lo + 1] - log_sd_[lo]));
}

}  // namespace fovx::sim
