#pragma once
// Test images: random integer images from rapidcheck, synthetic shapes, and the photographs that
// Debian's python3-skimage ships (found at run time; absent means the caller skips with a message).

#include <rapidcheck.h>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <vector>

namespace fovx::test {

/// A random CV_8U image of 1…max_side pixels per side.
inline rc::Gen<cv::Mat> random_grey_image(int max_side) {
  return rc::gen::mapcat(rc::gen::pair(rc::gen::inRange(1, max_side + 1), rc::gen::inRange(1, max_side + 1)), [](std::pair<int, int> size) {
    return rc::gen::map(rc::gen::container<std::vector<int>>(static_cast<std::size_t>(size.first * size.second), rc::gen::inRange(0, 256)),
                        [size](const std::vector<int>& values) {
                          cv::Mat image(size.first, size.second, CV_8U);
                          for (int i = 0; i < size.first * size.second; ++i) {
                            image.at<uchar>(i / size.second, i % size.second) = static_cast<uchar>(values[static_cast<std::size_t>(i)]);
                          }
                          return image;
                        });
  });
}

/// Filled rectangles and discs on a background, with Gaussian noise, from a seed.
inline cv::Mat synthetic_scene(unsigned seed, cv::Size size = {160, 120}) {
  cv::RNG rng(seed);
  cv::Mat image(size, CV_8U, cv::Scalar(rng.uniform(20, 90)));
  for (int i = 0; i < 6; ++i) {
    const cv::Point a(rng.uniform(0, size.width), rng.uniform(0, size.height));
    const cv::Scalar grey(rng.uniform(100, 250));
    if (i % 2) {
      cv::rectangle(image, a, a + cv::Point(rng.uniform(10, 60), rng.uniform(10, 50)), grey, cv::FILLED);
    } else {
      cv::circle(image, a, rng.uniform(5, 30), grey, cv::FILLED, cv::LINE_AA);
    }
  }
  cv::Mat noise(size, CV_8S);
  rng.fill(noise, cv::RNG::NORMAL, 0, 3);
  cv::Mat noisy;
  cv::add(image, noise, noisy, cv::noArray(), CV_8U);
  return noisy;
}

/// skimage's data directory, if the package is installed.
inline std::optional<std::filesystem::path> skimage_data_dir() {
  for (const char* dir : {"/usr/lib/python3/dist-packages/skimage/data", "/usr/share/python3-skimage/data"}) {
    if (std::filesystem::exists(std::filesystem::path(dir) / "camera.png")) return std::filesystem::path(dir);
  }
  return std::nullopt;
}

inline const std::vector<std::string>& skimage_photographs() {
  static const std::vector<std::string> names{"camera.png", "grass.png", "gravel.png", "rocket.jpg", "motorcycle_left.png"};
  return names;
}

/// |A ∩ B| / |A ∪ B| of two 0/255 edge images (1 when both are empty).
inline double intersection_over_union(const cv::Mat& a, const cv::Mat& b) {
  const int both = cv::countNonZero(a & b), either = cv::countNonZero(a | b);
  return either == 0 ? 1.0 : static_cast<double>(both) / either;
}

}  // namespace fovx::test
