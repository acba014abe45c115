// Benchmark of the camera preprocessing chain (§4.3.1) and of our Canny against cv::Canny.
// Not a test: it measures. Each figure is the median of repeated runs in this process, and ours is
// reported as a ratio to OpenCV measured in the same run on the same input.
//
// Usage: fovx_bench_edges [runs]   (default 30). Uses skimage's camera.png scaled to 640×480 when
// python3-skimage is installed, otherwise a synthetic 640×480 scene; also prints the edge-set IoU
// against cv::Canny for skimage's five photographs. Single thread; freed memory is kept (io/heap_policy.hpp).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "bench_cli.hpp"
#include "fovx/edges/canny.hpp"
#include "fovx/edges/preprocessing.hpp"
#include "fovx/io/heap_policy.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kSkimage = "/usr/lib/python3/dist-packages/skimage/data";

double median_ms(int runs, const std::function<void()>& work) {
  std::vector<double> times;
  for (int i = 0; i < runs; ++i) {
    const auto start = std::chrono::steady_clock::now();
    work();
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(times.begin(), times.begin() + runs / 2, times.end());
  return times[static_cast<std::size_t>(runs / 2)];
}

cv::Mat input_image() {
  cv::Mat grey = cv::imread((kSkimage / "camera.png").string(), cv::IMREAD_GRAYSCALE);
  if (grey.empty()) {
    std::printf("input: synthetic 640x480 scene (python3-skimage not installed)\n");
    grey = cv::Mat(480, 640, CV_8U, cv::Scalar(60));
    cv::circle(grey, {320, 240}, 120, cv::Scalar(200), cv::FILLED);
    cv::rectangle(grey, {40, 40}, {200, 160}, cv::Scalar(140), cv::FILLED);
    return grey;
  }
  std::printf("input: skimage camera.png scaled to 640x480\n");
  cv::resize(grey, grey, cv::Size(640, 480), 0, 0, cv::INTER_LINEAR);
  return grey;
}

fovx::HysteresisThresholds automatic_thresholds(const cv::Mat& grey) {
  const fovx::CannyStages stages = fovx::canny_gradient_stages(grey, fovx::CannyOptions{false});
  const fovx::ConcavityThresholds t =
      fovx::concavity_thresholds(fovx::threshold_histogram(stages, grey, fovx::ThresholdHistogram::gradient_magnitude));
  return {t.low, t.high};
}

void print_photograph_iou() {
  for (const char* name : {"camera.png", "grass.png", "gravel.png", "rocket.jpg", "motorcycle_left.png"}) {
    const cv::Mat grey = cv::imread((kSkimage / name).string(), cv::IMREAD_GRAYSCALE);
    if (grey.empty()) continue;
    const fovx::HysteresisThresholds t = automatic_thresholds(grey);
    cv::Mat oracle;
    cv::Canny(grey, oracle, t.low, t.high, 3, true);
    auto iou = [&](const fovx::HysteresisThresholds& th) {
      const cv::Mat ours = fovx::canny(grey, th, fovx::CannyOptions{false}).edges;
      const int either = cv::countNonZero(ours | oracle);
      return either == 0 ? 1.0 : static_cast<double>(cv::countNonZero(ours & oracle)) / either;
    };
    const fovx::HysteresisThresholds strict{std::nextafter(t.low, INFINITY), std::nextafter(t.high, INFINITY)};
    std::printf("IoU vs cv::Canny  %-20s %4dx%-4d T_l %6.1f T_h %6.1f  strict-threshold rule %.4f  eq. 2.51 rule %.4f\n", name, grey.cols,
                grey.rows, t.low, t.high, iou(strict), iou(t));
  }
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 30;
  CLI::App app{"The camera preprocessing chain (§4.3.1) and our Canny against cv::Canny, single thread"};
  app.add_option("runs", runs, "Repetitions; each figure is their median")->check(CLI::PositiveNumber)->capture_default_str();
  if (const auto status = fovx::bench::parse_failure(app, argc, argv)) return *status;
  cv::setNumThreads(1);
  // Keep freed memory in the process: on this sandbox every fresh page costs a slow fault, which would
  // otherwise dominate both sides' timings with allocation instead of arithmetic.
  fovx::keep_freed_memory_for_reuse();
  const cv::Mat grey = input_image();
  const fovx::HysteresisThresholds t = automatic_thresholds(grey);
  cv::Mat sink;
  const double chain = median_ms(runs, [&] { sink = fovx::preprocess_camera_image(grey).canny.edges; });
  const double ours = median_ms(runs, [&] { sink = fovx::canny(grey, t, fovx::CannyOptions{false}).edges; });
  const double opencv = median_ms(runs, [&] { cv::Canny(grey, sink, t.low, t.high, 3, true); });
  std::printf("runs %d, one thread (cv::setNumThreads(1)), freed memory kept in the process (io/heap_policy.hpp)\n", runs);
  std::printf("preprocessing chain, 640x480: median %.2f ms per image\n", chain);
  std::printf("Canny 640x480, ours: median %.2f ms; cv::Canny: median %.2f ms; ratio ours/OpenCV %.1f\n", ours, opencv, ours / opencv);
  print_photograph_iou();
  return 0;
}
