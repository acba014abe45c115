// spec: EQ-4.3
// U (or D) split into the straight legs of the segments (§4.4.1, Fig. 4.11a).
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "fovx/fusion/line_subsets.hpp"
#include "fovx/geometry/principal_components.hpp"
#include "support/rejection.hpp"
#include "support/tolerances.hpp"

using namespace fovx;

namespace {

std::vector<BoundaryPixel> pixels_of(const std::vector<std::pair<int, int>>& uv) {
  std::vector<BoundaryPixel> pixels;
  for (const auto& [u, v] : uv) pixels.push_back({u, v, false});
  return pixels;
}

std::vector<int> first_columns(const LineSplit& split) {
  std::vector<int> columns;
  for (const LineSubset& s : split.subsets) columns.push_back(s.pixels.front().u);
  return columns;
}

// The line of a set of pixel centres, computed here from the scatter's eigenvector.
Line2 line_through(const std::vector<BoundaryPixel>& pixels) {
  std::vector<Vec2> centres;
  for (const BoundaryPixel& p : pixels) centres.emplace_back(p.u, p.v);
  const auto pca = principal_components(centres);
  return Line2{pca.centroid, pca.eigenvectors.col(0)};
}

}  // namespace

TEST_CASE("a row of edge pixels, a step and a lone pixel, by hand", "[EQ-4.3][analytic]") {
  // v = 10 over columns 0–2, a step of 3 px to v = 13 over 3–5, a gap at 6, a lone pixel at 7.
  const LineSplit split = split_into_lines(pixels_of({{0, 10}, {1, 10}, {2, 10}, {3, 13}, {4, 13}, {5, 13}, {7, 5}}), 1.5);
  REQUIRE(split.subsets.size() == 2);
  CHECK(first_columns(split) == std::vector<int>{0, 3});
  CHECK(split.subsets[0].pixels.size() == 3);
  CHECK(split.subsets[1].pixels.size() == 3);
  CHECK(split.subsets[0].line.point.y() == fovx::test::near_exact(10.0));
  CHECK(std::abs(split.subsets[0].line.direction.y()) < 1e-12);
  CHECK(split.singletons == 1);
  // A digital line of slope ½: its first two pixels fix a level line, from which the third stands 1 px
  // off; at d = 1 px it stays one subset, at 0.5 px its staircase falls into four pairs.
  const auto slope = pixels_of({{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}, {6, 3}, {7, 3}});
  CHECK(split_into_lines(slope, 1.0).subsets.size() == 1);
  CHECK(first_columns(split_into_lines(slope, 0.5)) == std::vector<int>{0, 2, 4, 6});
  // The distance of a pixel from a line, by hand: (3, 4) from the u axis.
  CHECK(distance_from_line_px(Line2{Vec2::Zero(), Vec2::UnitX()}, BoundaryPixel{3, 4, false}) == 4.0);
  CHECK(fovx::test::rejected_argument([] { split_into_lines(pixels_of({{1, 0}, {2, 0}, {2, 1}}), 1.0); }) == "pixels[2]");
  CHECK(fovx::test::rejected_argument([] { split_into_lines({}, -1.0); }) == "max_distance_px");
}

TEST_CASE("the subsets partition U into straight runs of adjacent columns", "[EQ-4.3][property]") {
  rc::prop("random boundary pixels with gaps and jumps", [] {
    std::vector<std::pair<int, int>> uv;
    int v = *rc::gen::inRange(0, 100);
    for (int u = 0; u < 60; ++u) {
      if (*rc::gen::inRange(0, 10) == 0) continue;  // a column without a seed
      v += *rc::gen::element(0, 0, 0, 1, -1, 5);    // mostly straight, sometimes a jump
      uv.emplace_back(u, v);
    }
    const auto pixels = pixels_of(uv);
    const double d_max = *rc::gen::element(0.5, 1.0, 1.5, 3.0);
    const LineSplit split = split_into_lines(pixels, d_max);
    std::size_t covered = 0;
    for (std::size_t s = 0; s < split.subsets.size(); ++s) {
      const auto& subset = split.subsets[s].pixels;
      RC_ASSERT(subset.size() >= 2);
      covered += subset.size();
      for (std::size_t k = 1; k < subset.size(); ++k) RC_ASSERT(subset[k].u == subset[k - 1].u + 1);
      // Every pixel after the first two lies within d_max of the line through its predecessors.
      for (std::size_t k = 2; k < subset.size(); ++k) {
        const std::vector<BoundaryPixel> before(subset.begin(), subset.begin() + static_cast<long>(k));
        RC_ASSERT(distance_from_line_px(line_through(before), subset[k]) <= d_max);
      }
      // A subset stops where the next column's pixel is too far or missing.
      const auto next = std::find_if(pixels.begin(), pixels.end(), [&](const BoundaryPixel& p) { return p.u == subset.back().u + 1; });
      if (next != pixels.end()) RC_ASSERT(distance_from_line_px(line_through(subset), *next) > d_max);
    }
    RC_ASSERT(covered + static_cast<std::size_t>(split.singletons) == pixels.size());
  });
}
