#pragma once
// spec: ALG-pseudo-measurements (spec/4.4-cooperative-fusion.md) — §4.4.2: the tail scan's laser spots
// widened to the neighbouring columns they cover in the edge image, one seed per column.

#include <vector>

#include "fovx/core/vector_types.hpp"
#include "fovx/fusion/edge_pixels.hpp"

namespace fovx {

/// One projected tail point: its continuous edge-image pixel, its range and its depth in c.
struct TailPoint {
  Vec2 q_px = Vec2::Zero();
  double range_m = 0.0;  ///< > 0
  double z_c_m = 0.0;    ///< > 0
};

/// A seed of the column search: a real measurement or a pseudo-measurement that took its range.
struct Seed {
  Pixel pixel;
  double range_m = 0.0;
  bool real = true;
};

/// What the spot's size needs: the scanner's full divergence angle γ and the edge camera's focal length.
struct SpotProjection {
  double divergence_full_angle_rad = 0.0;  ///< (0, π), EQ-2.15
  double focal_length_px = 0.0;            ///< f_e of the edge image, > 0
  int width_px = 0;                        ///< of the edge image, ≥ 1
  int height_px = 0;
};

/// Every tail point's pixel (ALG-edge-pixel; points outside give none) and, in its row, every other column
/// u of the image whose centre the spot's image covers, |u − q_u| ≤ ρ with ρ = f_e·w(r)/(2 z_c) (EQ-2.15's
/// diameter w); then one seed per column,
/// the one with the smallest range (ties: the smaller v, then the real one), sorted by column (ERR-4.13).
/// Bad parameters or points are an InvalidArgument naming them (tail[i].range_m, …).
/// spec: ALG-pseudo-measurements
std::vector<Seed> column_seeds(const std::vector<TailPoint>& tail, const SpotProjection& spot);

}  // namespace fovx
