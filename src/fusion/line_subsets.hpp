#pragma once
// spec: EQ-4.3 (spec/4.4-cooperative-fusion.md) — §4.4.1: the boundary pixels U (or D) split into
// subsets that each follow one straight line, the legs of the trapezoidal segments.

#include <vector>

#include "fovx/fusion/edge_pixels.hpp"

namespace fovx {

/// A 2-D line through point along the unit direction.
struct Line2 {
  Vec2 point = Vec2::Zero();
  Vec2 direction = Vec2::UnitX();
};

/// One subset: at least two pixels of consecutive columns and the total-least-squares line through them.
struct LineSubset {
  std::vector<BoundaryPixel> pixels;
  Line2 line;
};

struct LineSplit {
  std::vector<LineSubset> subsets;  ///< in column order
  int singletons = 0;               ///< pixels left alone (no line): discarded, as Fig. 4.11a shows
};

/// The orthogonal distance of a pixel's centre from a line.
double distance_from_line_px(const Line2& line, const BoundaryPixel& pixel);

/// Walks the pixels (strictly increasing u, else an InvalidArgument naming pixels) and splits them: a
/// subset starts with two pixels of adjacent columns, takes the next column's pixel while it lies within
/// max_distance_px of the subset's refitted line, and closes at a farther pixel (which starts the next
/// subset) or at a missing column.
/// spec: EQ-4.3
LineSplit split_into_lines(const std::vector<BoundaryPixel>& pixels, double max_distance_px);

}  // namespace fovx
