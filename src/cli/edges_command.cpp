#include "fovx/cli/edges_command.hpp"

#include <filesystem>
#include <iomanip>
#include <new>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <ostream>

#include "fovx/cli/output_files.hpp"
#include "fovx/core/file_error.hpp"
#include "fovx/core/index.hpp"
#include "fovx/edges/preprocessing.hpp"

namespace fovx::cli {
namespace {

namespace fs = std::filesystem;

// The magnitude stretched to 0…255 for looking at it.
cv::Mat visible_magnitude(const cv::Mat& magnitude) {
  double hi = 0.0;
  cv::minMaxLoc(magnitude, nullptr, &hi);
  cv::Mat out;
  magnitude.convertTo(out, CV_8U, hi > 0.0 ? 255.0 / hi : 0.0);
  return out;
}

// The threshold histogram with its upper hull and the chosen T_l, T_h, as Fig. 2.13 draws it.
cv::Mat histogram_picture(const Histogram& h, const ConcavityThresholds& t) {
  const int width = 800, height = 300, bins = static_cast<int>(h.size());
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const std::vector<double> hull = upper_convex_hull(h);
  const double top = *std::max_element(hull.begin(), hull.end());
  auto point = [&](int g, double count) {
    return cv::Point(static_cast<int>(20 + (width - 40) * (g + 0.5) / bins),
                     static_cast<int>(height - 30 - (height - 60) * count / (top > 0 ? top : 1)));
  };
  for (int g = 0; g < bins; ++g) cv::line(image, point(g, 0), point(g, h[to_index(g)]), cv::Scalar(150, 150, 150));
  for (int g = 0; g + 1 < bins; ++g)
    cv::line(image, point(g, hull[to_index(g)]), point(g + 1, hull[to_index(g + 1)]), cv::Scalar(200, 0, 0), 2);
  for (auto [value, colour] : {std::pair{t.low, cv::Scalar(0, 160, 0)}, std::pair{t.high, cv::Scalar(0, 0, 220)}}) {
    const int g = std::min(bins - 1, static_cast<int>(value));
    cv::line(image, point(g, 0), point(g, top), colour, 1);
  }
  cv::putText(image, "threshold histogram (grey), upper convex hull (blue), T_l (green), T_h (red)", cv::Point(20, 20),
              cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  return image;
}

void write_stages(const PreprocessingResult& r, const fs::path& dir) {
  fs::create_directories(dir);
  write_png(dir / "0_input.png", r.grey);
  write_png(dir / "1_equalised.png", r.equalised);
  write_png(dir / "2_pyramid.png", r.pyramid);
  write_png(dir / "3_bilateral.png", r.filtered);
  write_png(dir / "4_gradient_magnitude.png", visible_magnitude(r.canny.magnitude));
  write_png(dir / "5_non_maximum_suppression.png", visible_magnitude(r.canny.thinned));
  write_png(dir / "6_edges.png", r.canny.edges);
  write_png(dir / "7_threshold_histogram.png", histogram_picture(r.threshold_histogram, r.thresholds));
}

// An image too large for this machine's memory is an error naming it, not OpenCV's or the C++ library's
// message about an allocation (a 30000 x 30000 PNG, say).
bool is_out_of_memory(const cv::Exception& e) { return e.code == cv::Error::StsNoMem; }

FileError too_large(const std::string& path, const cv::Mat& image) {
  const std::string size = image.empty() ? std::string() : " (" + std::to_string(image.cols) + " x " + std::to_string(image.rows) + " px)";
  return FileError(path, 0, "", "is too large to process with this machine's memory" + size);
}

// The most pixels `fovx edges` takes: its working images (equalised grey, the pyramid, gradients, their
// magnitude, the thinned and the edge image) took 15 bytes a pixel, 13.7 GB for a 30000 x 30000 PNG.
// 2^28 pixels (16384 x 16384) keep a run near 4 GB; the DMK 21F04's frames are 0.3·10⁶.
constexpr double kMaxEdgesPixels = 268435456.0;

void require_processable_size(const std::string& path, const cv::Mat& image) {
  if (static_cast<double>(image.total()) <= kMaxEdgesPixels) return;
  throw FileError(path, 0, "",
                  "has " + std::to_string(image.total()) + " px (" + std::to_string(image.cols) + " x " + std::to_string(image.rows) +
                      "); fovx edges takes at most 268435456 (16384 x 16384)");
}

cv::Mat read_image(const std::string& path) {
  if (!fs::is_regular_file(path)) return {};
  try {
    return cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    if (!is_out_of_memory(e)) throw;
  } catch (const std::bad_alloc&) {
  }
  throw too_large(path, {});
}

PreprocessingResult preprocessed(const cv::Mat& image, const PreprocessingParameters& parameters, const std::string& path) {
  try {
    return preprocess_camera_image(image, parameters);
  } catch (const cv::Exception& e) {
    if (!is_out_of_memory(e)) throw;
  } catch (const std::bad_alloc&) {
  }
  throw too_large(path, image);
}

}  // namespace

int run_edges(const EdgesRequest& request, std::ostream& out, std::ostream& err) {
  if (request.low.has_value() != request.high.has_value()) {
    err << "fovx edges: give both --low and --high, or neither\n";
    return 2;
  }
  const cv::Mat image = read_image(request.image_path);
  if (image.empty()) {
    err << "fovx edges: cannot read an image from '" << request.image_path << "'\n";
    return 2;
  }
  require_processable_size(request.image_path, image);
  cv::Mat eight_bit = image;
  if (image.depth() == CV_16U) image.convertTo(eight_bit, CV_8U, 1.0 / 257.0);
  if (eight_bit.channels() == 4) cv::cvtColor(eight_bit, eight_bit, cv::COLOR_BGRA2BGR);
  PreprocessingParameters parameters;
  if (request.grey_level_histogram) parameters.histogram = ThresholdHistogram::grey_level;
  if (request.mean_of_four) parameters.pyramid = PyramidDownsampling::mean_of_four;
  PreprocessingResult r = preprocessed(eight_bit, parameters, request.image_path);
  std::string chosen = std::string(request.grey_level_histogram ? "grey-level" : "gradient-magnitude") + " histogram, " +
                       fovx::source_name(r.thresholds.source);
  if (request.low) {
    r.thresholds = ConcavityThresholds{*request.low, *request.high, 0.0, ConcavityThresholds::Source::deepest_concavity};
    r.canny.edges = hysteresis(r.canny.thinned, HysteresisThresholds{*request.low, *request.high});
    chosen = "given on the command line";
  }
  if (const fs::path parent = fs::path(request.output_path).parent_path(); !parent.empty()) fs::create_directories(parent);
  write_image(request.output_path, r.canny.edges);
  if (!request.stages_dir.empty()) write_stages(r, request.stages_dir);
  out << std::setprecision(6) << "T_l = " << r.thresholds.low << ", T_h = " << r.thresholds.high
      << ", E(T_h) = " << r.thresholds.balance_at_high << " (" << chosen << "); " << cv::countNonZero(r.canny.edges) << " edge pixels in "
      << r.canny.edges.cols << "x" << r.canny.edges.rows << "; " << (r.usability.usable ? "usable" : "UNUSABLE") << " ("
      << 100.0 * r.usability.saturated_fraction << " % saturated); wrote " << request.output_path
      << (request.stages_dir.empty() ? "" : " and the stages in " + request.stages_dir) << "\n";
  return r.usability.usable ? 0 : 1;
}

}  // namespace fovx::cli
