#pragma once
// spec: ALG-trapezoids (spec/4.4-cooperative-fusion.md) — §4.4.1, Fig. 4.11b: an upper and a lower leg
// over the same columns make one trapezoidal segment whose bases run along the search axis.

#include <array>
#include <string_view>
#include <vector>

#include "fovx/fusion/line_subsets.hpp"

namespace fovx {

/// One segment: columns first_u … last_u, bases on the column boundaries first_u − ½ and last_u + ½,
/// legs on the upper and lower lines. Corners: upper-left, upper-right, lower-right, lower-left.
struct Trapezoid {
  int first_u = 0;
  int last_u = 0;
  Line2 upper;
  Line2 lower;
  std::array<Vec2, 4> corners_px;
};

struct TrapezoidSplit {
  std::vector<Trapezoid> trapezoids;  ///< by first column
  int single_column = 0;              ///< pairs overlapping in one column only: no trapezoid
  int crossed_legs = 0;               ///< pairs whose legs meet or cross within their columns
};

/// The leg's row at column u (the line is not vertical: its pixels lie in distinct columns); a vertical
/// leg is an InvalidArgument naming argument, the leg's direction ("upper.direction").
double leg_row_px(const Line2& leg, double u, std::string_view argument = "leg.direction");

/// The trapezoid over columns first_u … last_u between the legs, its corners at the bases u = first_u − ½
/// and last_u + ½.
/// spec: ALG-trapezoids
Trapezoid trapezoid_over(int first_u, int last_u, const Line2& upper, const Line2& lower);

/// Every pair of an upper subset (from U) and a lower one (from D) whose columns overlap in at least two
/// columns gives the trapezoid over the overlap; one-column overlaps and crossed legs are counted.
/// spec: ALG-trapezoids
TrapezoidSplit trapezoids_from(const std::vector<LineSubset>& upper, const std::vector<LineSubset>& lower);

}  // namespace fovx
