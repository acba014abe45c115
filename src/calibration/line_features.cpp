#include "fovx/calibration/line_features.hpp"

#include <cmath>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/geometry/principal_components.hpp"
#include "fovx/geometry/unit_vector.hpp"

namespace fovx {
namespace {

double cross2(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

}  // namespace

double point_line_distance_px(const Vec2& a, const Vec2& b, const Vec2& e) { return std::abs(signed_point_line_distance_px(a, b, e)); }

double signed_point_line_distance_px(const Vec2& a, const Vec2& b, const Vec2& e) {
  require_finite(a, "a");
  require_finite(b, "b");
  require_finite(e, "e");
  const Vec2 ab = b - a;
  require_finite_result(ab, "b - a", "a and b");
  if (ab.isZero(0.0)) throw InvalidArgument("b", "must differ from a: the line is undefined");
  const double n2 = ab.squaredNorm();
  if (squared_norm_is_normal(n2)) {
    const double distance = cross2(ab, e - a) / std::sqrt(n2);
    if (std::isfinite(distance)) return distance;
  }
  // Corners beyond 10¹⁵⁴ px (or closer than 10⁻¹⁵⁴ px): ‖ab‖² or ab × (e − a) overflows, the distance need not.
  return cross2(unit_vector(ab), e - a);
}

Vec3 projection_onto_line(const Vec3& m0, const Vec3& n, const Vec3& u) {
  require_finite(m0, "m0");
  require_finite(n, "n");
  require_finite(u, "u");
  if (n.isZero(0.0)) throw InvalidArgument("n", "must not be the zero vector");
  const double nn = n.dot(n);
  if (squared_norm_is_normal(nn)) {
    const Vec3 printed = m0 + n * (n.dot(u - m0) / nn);
    if (printed.allFinite()) return printed;
  }
  // n·n or n·(u − m0) left the doubles (n beyond 1e154 or below 1e-154, or far apart points): the
  // foot does not depend on n's length, so the unit vector gives it.
  const Vec3 direction = unit_vector(n);
  return m0 + direction * direction.dot(u - m0);
}

Vec3 beam_meeting_line(const Line3& line, const Vec3& p_l) {
  require_finite(p_l, "p_l");
  const Vec3 d = p_l.normalized();
  // s·d = m0 + λ·n in x and z: the 2×2 system by Cramer's rule.
  const double det = -d.x() * line.n.z() + d.z() * line.n.x();
  if (!(std::abs(det) > 1e-12)) throw InvalidArgument("p_l", "its beam runs parallel to the line");
  const double s = (-line.m0.x() * line.n.z() + line.m0.z() * line.n.x()) / det;
  return s * d;
}

Line3 regression_line(const std::vector<Vec3>& points) {
  if (points.size() < 2) throw InvalidArgument("points", "needs at least two points, got " + std::to_string(points.size()));
  const PrincipalComponents<3> pca = principal_components(points);
  if (!(pca.scatter.trace() > 0.0)) throw InvalidArgument("points", "are all the same point: no line");
  Vec3 n = pca.eigenvectors.col(0).normalized();
  if (n.dot(points.back() - points.front()) < 0.0) n = -n;
  return Line3{pca.centroid, n};
}

}  // namespace fovx
