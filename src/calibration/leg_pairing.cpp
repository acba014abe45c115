#include "fovx/calibration/leg_pairing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "fovx/core/require.hpp"
#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/sensors/camera_model.hpp"

namespace fovx {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kMinViews = 6;

CalibrationView labelled(const CalibrationView& view, int apex, int e_leg_end) {
  const std::array<Vec2, 3> corners{view.a_px, view.b_px, view.c_px};
  const int f_leg_end = 3 - apex - e_leg_end;
  CalibrationView out = view;
  out.a_px = corners[static_cast<std::size_t>(apex)];
  out.b_px = corners[static_cast<std::size_t>(e_leg_end)];
  out.c_px = corners[static_cast<std::size_t>(f_leg_end)];
  return out;
}

// The acute angle between two image directions, degrees; 0 for a vanishing one.
double line_angle_deg(const Vec2& u, const Vec2& v) {
  const double norms = u.norm() * v.norm();
  if (!(norms > 1e-12)) return 0.0;
  return std::acos(std::min(1.0, std::abs(u.dot(v)) / norms)) / kDeg;
}

// Where the line e + s·(f − e) meets the line through p and q, as s; far away when they are parallel.
double crossing_parameter(const Vec2& e, const Vec2& f, const Vec2& p, const Vec2& q) {
  const Vec2 d = f - e, u = q - p;
  const double det = d.x() * u.y() - d.y() * u.x();
  if (std::abs(det) < 1e-12 * d.norm() * u.norm()) return 1e12;
  const Vec2 w = p - e;
  return (w.x() * u.y() - w.y() * u.x()) / det;
}

// The index of the one side value whose sign the other two do not share; −1 when all three agree.
int corner_alone_on_its_side(const std::array<double, 3>& side) {
  for (std::size_t k = 0; k < 3; ++k) {
    const bool here = side[k] > 0, next = side[(k + 1) % 3] > 0, after = side[(k + 2) % 3] > 0;
    if (here != next && next == after) return static_cast<int>(k);
  }
  return -1;
}

PairedViewOutcome outcome_at(const CalibrationView& view, const Mat3& K, const Mat4& T, const LegPairingOptions& o) {
  PairedViewOutcome out;
  out.pairing = paired_legs(view, K, T);
  std::ostringstream why;
  why.precision(3);
  if (!out.pairing) {
    why << "the scan's image line does not cross the triangle at the current mounting";
  } else if (!pairing_is_unambiguous(*out.pairing, o)) {
    why << "the legs cannot be told apart: a corner " << out.pairing->apex_margin_px
        << " px from the scan's image line, the legs' crossings " << out.pairing->leg_margin_px << " px apart (at least " << o.min_margin_px
        << " px needed)";
  } else if (out.pairing->crossing_angle_deg < o.min_crossing_angle_deg) {
    why << "degenerate view: the scan meets a leg at " << out.pairing->crossing_angle_deg << " deg in the image (at least "
        << o.min_crossing_angle_deg << " deg needed)";
  }
  out.why_not = why.str();
  out.used = out.why_not.empty();
  return out;
}

bool same_pairing(const std::vector<PairedViewOutcome>& a, const std::vector<PairedViewOutcome>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const PairedViewOutcome& x, const PairedViewOutcome& y) {
    if (x.used != y.used || x.pairing.has_value() != y.pairing.has_value()) return false;
    return !x.pairing || (x.pairing->apex == y.pairing->apex && x.pairing->e_leg_end == y.pairing->e_leg_end);
  });
}

// A laser point's image, checked before it is projected: E or F with K and T_c_from_l can overflow
// together, and the message is to name the view's point, not a projection helper's parameter. A point
// behind the camera has no image, however far it lies.
std::optional<Vec2> laser_point_image(const Mat3& K, const Mat4& T_c_from_l, const Vec3& p_l, const char* member) {
  require_finite(K, "K");
  const Vec3 p_c = transform_point(T_c_from_l, p_l);
  const Vec3 q = K * p_c;
  if (!(q.z() <= 0.0)) require_finite_result(q, std::string("view.") + member, std::string("K, T_c_from_l and view.") + member);
  return project_camera_point(K, p_c);
}

}  // namespace

std::optional<LegPairing> paired_legs(const CalibrationView& view, const Mat3& K, const Mat4& T_c_from_l) {
  require_finite_view(view, "view");
  require_rigid_transform(T_c_from_l, "T_c_from_l");
  const auto e = laser_point_image(K, T_c_from_l, view.E_l_m, "E_l_m");
  const auto f = laser_point_image(K, T_c_from_l, view.F_l_m, "F_l_m");
  if (!e || !f || !((*f - *e).norm() > 1e-9)) return std::nullopt;
  const Vec2 scan = *f - *e;
  const std::array<Vec2, 3> corners{view.a_px, view.b_px, view.c_px};
  std::array<double, 3> side{};
  for (std::size_t k = 0; k < 3; ++k) side[k] = signed_point_line_distance_px(*e, *f, corners[k]);
  const int apex = corner_alone_on_its_side(side);
  if (apex < 0) return std::nullopt;
  const int first = apex == 0 ? 1 : 0, second = 3 - apex - first;
  const double along_first = crossing_parameter(*e, *f, corners[static_cast<std::size_t>(apex)], corners[static_cast<std::size_t>(first)]);
  const double along_second =
      crossing_parameter(*e, *f, corners[static_cast<std::size_t>(apex)], corners[static_cast<std::size_t>(second)]);
  // E at parameter 0 and F at 1 of the line e→f: the assignment whose crossings lie nearer to them.
  const double e_to_first = std::abs(along_first) + std::abs(along_second - 1.0);
  const double e_to_second = std::abs(along_second) + std::abs(along_first - 1.0);
  LegPairing p;
  p.apex = apex;
  p.e_leg_end = e_to_first <= e_to_second ? first : second;
  p.view = labelled(view, apex, p.e_leg_end);
  p.apex_margin_px = std::min({std::abs(side[0]), std::abs(side[1]), std::abs(side[2])});
  p.leg_margin_px = 0.5 * std::abs(e_to_first - e_to_second) * scan.norm();
  p.rms_px = calibration_residuals({p.view}, K, T_c_from_l).norm() / std::sqrt(2.0);
  p.crossing_angle_deg = std::min(line_angle_deg(scan, p.view.b_px - p.view.a_px), line_angle_deg(scan, p.view.c_px - p.view.a_px));
  return p;
}

bool pairing_is_unambiguous(const LegPairing& pairing, const LegPairingOptions& options) {
  return pairing.apex_margin_px >= options.min_margin_px && pairing.leg_margin_px >= options.min_margin_px;
}

PairedCalibration solve_with_paired_legs(const std::vector<CalibrationView>& views, const Mat3& K, const Mat4& initial,
                                         const LegPairingOptions& options) {
  PairedCalibration out;
  Mat4 T = initial;
  for (;;) {
    std::vector<PairedViewOutcome> outcomes;
    for (const CalibrationView& v : views) outcomes.push_back(outcome_at(v, K, T, options));
    const bool stable = out.result && same_pairing(outcomes, out.views);
    out.views = std::move(outcomes);
    if (stable || out.rounds == options.max_rounds) {
      out.pairing_stable = stable;
      return out;
    }
    std::vector<CalibrationView> used;
    for (const PairedViewOutcome& o : out.views) {
      if (o.used) used.push_back(o.pairing->view);
    }
    if (static_cast<int>(used.size()) < kMinViews) {
      out.result.reset();
      out.why_not = "only " + std::to_string(used.size()) + " views with the legs told apart and well crossed; 6 are needed";
      return out;
    }
    out.result = solve_extrinsics(used, K, T, options.solver);
    T = out.result->T_c_from_l;
    ++out.rounds;
  }
}

}  // namespace fovx
