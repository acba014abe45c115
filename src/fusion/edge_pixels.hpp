#pragma once
// spec: ALG-edge-pixel, ALG-search-axis, ALG-column-search (spec/4.3-preprocessing.md,
// spec/4.4-cooperative-fusion.md) — the first steps of the segmentation of §4.4.1: projected laser points
// as pixels of the edge image, the axis to search along, and the nearest edge pixels above and below
// each seed in its column.

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "fovx/core/vector_types.hpp"

namespace fovx {

/// A pixel of the edge image: u the column, v the row.
struct Pixel {
  int u = 0;
  int v = 0;
  bool operator==(const Pixel&) const = default;
};

/// The pixel whose centre is nearest to q_px, (⌊u + ½⌋, ⌊v + ½⌋), or nullopt outside a width × height
/// image (or for a non-finite point).
/// spec: ALG-edge-pixel
std::optional<Pixel> edge_pixel(const Vec2& q_px, int width_px, int height_px);

enum class SearchAxis {
  columns,  ///< search along v inside a column u: the projected scan runs closer to the u axis
  rows,     ///< search along u inside a row v
};

struct SearchAxisChoice {
  SearchAxis axis = SearchAxis::columns;
  double beta_rad = 0.0;  ///< angle of the tail's principal direction to the u axis, in [0, π/2]
};

/// The search axis from the tail scan's projected points (continuous edge-image coordinates): columns
/// when the principal direction is within 45° of the u axis (β = 45° included), rows otherwise; nullopt
/// for fewer than two distinct points.
/// spec: ALG-search-axis
std::optional<SearchAxisChoice> search_axis(const std::vector<Vec2>& tail_px);

/// A boundary pixel found by the column search; border when the image border stood in for an edge.
struct BoundaryPixel {
  int u = 0;
  int v = 0;
  bool border = false;
  bool operator==(const BoundaryPixel&) const = default;
};

struct ColumnSearchResult {
  std::vector<BoundaryPixel> U;  ///< above the seeds (smaller v), sorted by u, one per column at most
  std::vector<BoundaryPixel> D;  ///< below the seeds, likewise
  int seeds_on_edges = 0;        ///< seeds that were edge pixels themselves: their columns contribute nothing
};

/// From every seed (at most one per column, inside the image) the nearest edge pixel upwards into U and
/// downwards into D, the image border (row 0 or h − 1, marked border) where there is none; a seed on an
/// edge pixel ends its search at once. edges is CV_8U, non-zero = edge. Several seeds in one column, a
/// seed outside the image or an edge image of another type are an InvalidArgument naming seeds or edges.
/// spec: ALG-column-search
ColumnSearchResult column_search(const cv::Mat& edges, const std::vector<Pixel>& seeds);

}  // namespace fovx
