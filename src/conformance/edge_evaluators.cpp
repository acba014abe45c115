// Conformance evaluators for spec/2.4-segmentation.md and the preprocessing chain of
// spec/4.3-preprocessing.md. Images are arrays of rows of numbers; edge images come back as 0/1.

#include "fovx/conformance/registry.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/edges/canny.hpp"
#include "fovx/edges/histogram_concavity.hpp"
#include "fovx/edges/image_filters.hpp"
#include "fovx/edges/preprocessing.hpp"
#include "fovx/edges/segmentation_check.hpp"

namespace fovx::conformance {
namespace {

using nlohmann::json;

json kernel_pair(const cv::Mat& x, const cv::Mat& y) { return json{{"H_x", image_to_json(x)}, {"H_y", image_to_json(y)}}; }

DerivativeOperator operator_from(Inputs& in) {
  const std::string name = in.text("operator");
  if (name == "central_difference") return DerivativeOperator::central_difference;
  if (name == "prewitt") return DerivativeOperator::prewitt;
  if (name == "sobel") return DerivativeOperator::sobel;
  throw InvalidArgument("operator", "must be central_difference, prewitt or sobel");
}

json binary(const cv::Mat& edges) { return image_to_json(edges / 255); }

json eq_2_39(Inputs& in) {
  const int width = in.integer("width"), height = in.integer("height");
  // Named as the vector names them: check_segmentation names its cv::Size argument image_size.
  if (width <= 0) throw InvalidArgument("width", "must be positive (got " + std::to_string(width) + ")");
  if (height <= 0) throw InvalidArgument("height", "must be positive (got " + std::to_string(height) + ")");
  const cv::Size size(width, height);
  Segments segments;
  for (Inputs& segment : in.objects("segments")) {
    std::vector<cv::Point> pixels;
    const std::vector<double> u = segment.numbers("u"), v = segment.numbers("v");
    if (u.size() != v.size()) throw ProtocolError("a segment's 'u' and 'v' must have one length");
    const std::string name = indexed("segments", segments.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
      pixels.emplace_back(whole_number(u[i], indexed(name + ".u", i)), whole_number(v[i], indexed(name + ".v", i)));
    }
    segment.finish();
    segments.push_back(pixels);
  }
  const SegmentationCheck c = check_segmentation(segments, size);
  return json{
      {"complete", c.unassigned.empty()}, {"disjoint", c.overlapping.empty()}, {"connected", c.disconnected.empty()}, {"holds", c.holds()}};
}

json eq_2_40(Inputs& in) {
  const ImageGradient g = image_gradient(in.image("image"), DerivativeOperator::central_difference);
  return json{{"du", image_to_json(g.du)}, {"dv", image_to_json(g.dv)}};
}

json eq_2_41(Inputs& in) {
  const cv::Mat image = in.image("image");
  const int u = in.integer("u"), v = in.integer("v");
  if (u < 0 || u >= image.cols) throw InvalidArgument("u", "must lie inside the image");
  if (v < 0 || v >= image.rows) throw InvalidArgument("v", "must lie inside the image");
  const ImageGradient g = image_gradient(image, DerivativeOperator::central_difference);
  return json{{"gradient", {g.du.at<double>(v, u), g.dv.at<double>(v, u)}}};
}

ImageGradient pixel_gradient(Inputs& in) {
  ImageGradient g{cv::Mat(1, 1, CV_64F, cv::Scalar(in.number("du"))), cv::Mat(1, 1, CV_64F, cv::Scalar(in.number("dv")))};
  if (!cv::checkRange(g.du)) throw InvalidArgument("du", "must be finite");
  if (!cv::checkRange(g.dv)) throw InvalidArgument("dv", "must be finite");
  return g;
}

json eq_2_42(Inputs& in) { return json{{"magnitude", gradient_magnitude(pixel_gradient(in)).at<double>(0, 0)}}; }
json eq_2_50(Inputs& in) { return json{{"theta_rad", gradient_direction(pixel_gradient(in)).at<double>(0, 0)}}; }

json eq_2_43(Inputs& in) {
  const std::vector<double> f = in.numbers("f");
  return json{{"derivative", central_difference(f, in.integer("u"))}};
}

json eq_2_44(Inputs&) { return kernel_pair(central_difference_kernel_x(), central_difference_kernel_y()); }
json eq_2_45(Inputs&) { return kernel_pair(prewitt_kernel_x(), prewitt_kernel_y()); }
json eq_2_47(Inputs&) { return json{{"H_G", image_to_json(binomial_kernel_3x3())}}; }
json eq_2_48(Inputs&) { return kernel_pair(sobel_kernel_x(), sobel_kernel_y()); }

json eq_2_46(Inputs& in) {
  const double sigma = in.number("sigma_px");
  return json{{"kernel", image_to_json(gaussian_kernel(sigma, in.integer("radius_px")))}};
}

json eq_2_49(Inputs& in) {
  const cv::Mat image = in.image("image");
  const ImageGradient g = image_gradient(image, operator_from(in));
  return json{{"D_x", image_to_json(g.du)}, {"D_y", image_to_json(g.dv)}};
}

json eq_2_51(Inputs& in) {
  const cv::Mat thinned = in.image("thinned");
  const double low = in.number("low");
  return json{{"edges", binary(hysteresis(thinned, {low, in.number("high")}))}};
}

json non_maximum_suppression_eval(Inputs& in) {
  const CannyStages s = canny_gradient_stages(in.image("image"), CannyOptions{false});
  return json{{"thinned", image_to_json(s.thinned)}};
}

json canny_eval(Inputs& in) {
  const cv::Mat image = in.image("image");
  const double low = in.number("low"), high = in.number("high");
  return json{{"edges", binary(canny(image, {low, high}, CannyOptions{in.flag("smooth_binomial")}).edges)}};
}

json eq_2_52(Inputs& in) {
  const Histogram h = in.numbers("h");
  return json{{"hull", upper_convex_hull(h)}, {"k", concavity_depth(h)}};
}

json eq_2_53(Inputs& in) { return json{{"E", balance(in.numbers("h"))}}; }

json concavity_thresholds_eval(Inputs& in) {
  const ConcavityThresholds t = concavity_thresholds(in.numbers("h"));
  return json{{"low", t.low}, {"high", t.high}, {"balance_at_high", t.balance_at_high}, {"source", source_name(t.source)}};
}

json preprocessing_eval(Inputs& in) {
  const PreprocessingResult r = preprocess_camera_image(in.grey_image("image"));
  return json{{"width", r.canny.edges.cols}, {"height", r.canny.edges.rows}, {"edge_pixels", cv::countNonZero(r.canny.edges)},
              {"low", r.thresholds.low},     {"high", r.thresholds.high},    {"usable", r.usability.usable}};
}

json usability_eval(Inputs& in) {
  const ImageUsability u = image_usability(in.grey_image("image"));
  return json{{"usable", u.usable}, {"saturated_fraction", u.saturated_fraction}};
}

}  // namespace

std::vector<Evaluator> edge_evaluators() {
  return {
      {"EQ-2.39", eq_2_39},
      {"EQ-2.40", eq_2_40},
      {"EQ-2.41", eq_2_41},
      {"EQ-2.42", eq_2_42},
      {"EQ-2.43", eq_2_43},
      {"EQ-2.44", eq_2_44},
      {"EQ-2.45", eq_2_45},
      {"EQ-2.46", eq_2_46},
      {"EQ-2.47", eq_2_47},
      {"EQ-2.48", eq_2_48},
      {"EQ-2.49", eq_2_49},
      {"EQ-2.50", eq_2_50},
      {"EQ-2.51", eq_2_51},
      {"EQ-2.52", eq_2_52},
      {"EQ-2.53", eq_2_53},
      {"ALG-non-maximum-suppression", non_maximum_suppression_eval},
      {"ALG-canny", canny_eval},
      {"ALG-concavity-thresholds", concavity_thresholds_eval},
      {"ALG-preprocessing-chain", preprocessing_eval},
      {"ALG-image-usability", usability_eval},
  };
}

}  // namespace fovx::conformance
