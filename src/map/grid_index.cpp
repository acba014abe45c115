#include "fovx/map/grid_index.hpp"

#include <cmath>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {
namespace {

constexpr int kOctomapKeyOffset = 1 << 15;

// The reason names the cell size and the origin: a subnormal cell size puts every point too far.
int checked_floor(double value, const char* argument, const char* reason) {
  if (!(std::abs(value) < 2e9)) throw InvalidArgument(argument, reason);
  return static_cast<int>(std::floor(value));
}

}  // namespace

CellIndex cell_index(const Vec3& p_i, const Vec3& t_mi, double d_m) {
  require_finite(p_i, "p_i");
  require_finite(t_mi, "t_mi");
  require_positive(d_m, "d_m");
  CellIndex index;
  for (int a = 0; a < 3; ++a) index(a) = checked_floor((p_i(a) - t_mi(a)) / d_m + 0.5, "p_i", "lies 2e9 cells of d_m or more from t_mi");
  return index;
}

Vec3 cell_centre(const CellIndex& p_m, const Vec3& t_mi, double d_m) {
  require_finite(t_mi, "t_mi");
  require_positive(d_m, "d_m");
  return p_m.cast<double>() * d_m + t_mi;
}

CellIndex octomap_key(const Vec3& p, double resolution_m, const char* argument) {
  require_finite(p, argument);
  require_positive(resolution_m, "resolution_m");
  const double factor = 1.0 / resolution_m;
  CellIndex key;
  for (int a = 0; a < 3; ++a) {
    key(a) = checked_floor(factor * p(a), argument, "lies 2e9 cells of resolution_m or more from the origin") + kOctomapKeyOffset;
    if (key(a) < 0 || key(a) >= 2 * kOctomapKeyOffset) {
      throw InvalidArgument(argument, "lies outside the OcTree's range of ±32768 cells");
    }
  }
  return key;
}

bool lies_inside_tree(const Vec3& p, double resolution_m) {
  return p.allFinite() && p.cwiseAbs().maxCoeff() / resolution_m < kTreeHalfWidthCells;
}

}  // namespace fovx
