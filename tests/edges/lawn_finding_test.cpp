// A photographed lawn through §4.3.1's chain (fixtures/images/README.md): the thresholds of the histogram's
// concavity are set over the whole image, so what a lawn's grain yields depends on what else the image
// holds. docs/simulator.md, "The camera's grass", rests on this.
#include <catch2/catch.hpp>
#include <opencv2/imgcodecs.hpp>

#include "fovx/edges/preprocessing.hpp"

namespace {

const char* const kPhoto = FOVX_SOURCE_DIR "/fixtures/images/lawn_photographer.png";

double edge_share(const cv::Mat& edges) { return cv::countNonZero(edges) / static_cast<double>(edges.total()); }

}  // namespace

TEST_CASE("a photographed lawn keeps few edges beside strong structure and is an edge field alone", "[edges][finding]") {
  const cv::Mat photo = cv::imread(kPhoto, cv::IMREAD_GRAYSCALE);
  REQUIRE(photo.rows == 512);
  REQUIRE(photo.cols == 512);
  const cv::Mat edges = fovx::preprocess_camera_image(photo).canny.edges;
  REQUIRE(edges.rows == 256);
  // The lawn right and left of the photographer and his tripod, in the half-resolution edge image.
  CHECK(edge_share(edges(cv::Range(165, 256), cv::Range(200, 256))) < 0.06);
  CHECK(edge_share(edges(cv::Range(165, 256), cv::Range(0, 40))) < 0.06);
  // The same lawn cut out alone: the equalisation stretches its grain over the whole range.
  const cv::Mat lawn = photo(cv::Range(330, 512), cv::Range(400, 512)).clone();
  CHECK(edge_share(fovx::preprocess_camera_image(lawn).canny.edges) > 0.2);
}
