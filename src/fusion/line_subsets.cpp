#include "fovx/fusion/line_subsets.hpp"

#include <cmath>
#include <string>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/geometry/principal_components.hpp"

namespace fovx {
namespace {

Line2 fitted_line(const std::vector<BoundaryPixel>& pixels) {
  std::vector<Vec2> centres;
  centres.reserve(pixels.size());
  for (const BoundaryPixel& p : pixels) centres.emplace_back(p.u, p.v);
  const PrincipalComponents<2> pca = principal_components(centres);
  return Line2{pca.centroid, pca.eigenvectors.col(0)};
}

}  // namespace

double distance_from_line_px(const Line2& line, const BoundaryPixel& pixel) {
  const Vec2 d = Vec2(pixel.u, pixel.v) - line.point;
  return std::abs(line.direction.x() * d.y() - line.direction.y() * d.x());
}

LineSplit split_into_lines(const std::vector<BoundaryPixel>& pixels, double max_distance_px) {
  require_non_negative(max_distance_px, "max_distance_px");
  for (std::size_t i = 1; i < pixels.size(); ++i) {
    if (pixels[i].u <= pixels[i - 1].u) {
      throw InvalidArgument("pixels[" + std::to_string(i) + "]",
                            "must lie in a column right of pixels[" + std::to_string(i - 1) + "]'s (the columns u strictly increase)");
    }
  }
  LineSplit split;
  std::size_t i = 0;
  while (i < pixels.size()) {
    if (i + 1 == pixels.size() || pixels[i + 1].u != pixels[i].u + 1) {
      ++split.singletons;
      ++i;
      continue;
    }
    LineSubset subset{{pixels[i], pixels[i + 1]}, {}};
    subset.line = fitted_line(subset.pixels);
    std::size_t j = i + 2;
    while (j < pixels.size() && pixels[j].u == subset.pixels.back().u + 1 &&
           distance_from_line_px(subset.line, pixels[j]) <= max_distance_px) {
      subset.pixels.push_back(pixels[j]);
      subset.line = fitted_line(subset.pixels);
      ++j;
    }
    split.subsets.push_back(std::move(subset));
    i = j;
  }
  return split;
}

}  // namespace fovx
