// Rig poses from which both sensors see the whole calibration target (§3.1.5's
// "30 corresponding recordings from different poses"), drawn at random and kept when they pass.
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/geometry/rotation.hpp"
#include "fovx/sensors/camera.hpp"
#include "fovx/sim/scenario.hpp"

namespace fovx::sim {
namespace {

constexpr double kImageMarginPx = 10.0;
constexpr double kBeamAngleMarginRad = 0.05;

double uniform_in(Rng& rng, double lo, double hi) { return lo + (hi - lo) * rng.uniform01(); }

Vec3 point_o(const TriangleTarget& t, double x, double y) {
  return t.T_o_from_t.topLeftCorner<3, 3>() * Vec3(x, y, 0.0) + t.T_o_from_t.topRightCorner<3, 1>();
}

// The three corners of the black triangle in t: base left, base right, apex.
std::array<Vec2, 3> black_corners(const TriangleTarget& t) {
  return {Vec2(-0.5 * t.base_m, 0.0), Vec2(0.5 * t.base_m, 0.0), Vec2(0.0, t.height_m)};
}

// The corners of the white border: the black triangle scaled about its incentre by (r + border) / r.
std::array<Vec2, 3> outer_corners(const TriangleTarget& t) {
  const double leg = std::hypot(0.5 * t.base_m, t.height_m);
  const double inradius = 0.5 * t.base_m * t.height_m / (0.5 * (t.base_m + 2.0 * leg));
  const Vec2 incentre(0.0, inradius);
  auto corners = black_corners(t);
  for (Vec2& c : corners) c = incentre + (c - incentre) * ((inradius + t.border_m) / inradius);
  return corners;
}

Mat4 candidate_laser_pose(const TriangleTarget& target, const TargetViews& v, Rng& rng) {
  const double distance = uniform_in(rng, v.min_distance_m, v.max_distance_m);
  const double azimuth = uniform_in(rng, -v.max_offset_rad, v.max_offset_rad);
  const double elevation = uniform_in(rng, -0.5 * v.max_offset_rad, 0.5 * v.max_offset_rad);
  const double fraction = uniform_in(rng, v.min_height_fraction, v.max_height_fraction);
  const double roll = uniform_in(rng, -v.max_roll_rad, v.max_roll_rad);
  const Vec3 aim_t(0.0, fraction * target.height_m, 0.0);
  const Vec3 position_t =
      aim_t + distance * Vec3(std::sin(azimuth) * std::cos(elevation), std::sin(elevation), std::cos(azimuth) * std::cos(elevation));
  const Vec3 z_l = (aim_t - position_t).normalized();
  // The scan plane runs along the target's base, turned by the roll about the viewing axis.
  const Vec3 x_level = (Vec3::UnitX() - Vec3::UnitX().dot(z_l) * z_l).normalized();
  const Vec3 x_l = std::cos(roll) * x_level + std::sin(roll) * z_l.cross(x_level);
  Mat3 R_t_from_l;
  R_t_from_l << x_l, z_l.cross(x_l), z_l;
  return target.T_o_from_t * homogeneous_transform(R_t_from_l, position_t);
}

bool target_is_first_hit(const Scene& scene, const Vec3& from_o, const Vec3& to_o) {
  const Vec3 d = to_o - from_o;
  const auto hit = first_hit(scene, Ray{from_o, d.normalized()}, d.norm() + 0.05);
  return hit && std::abs(hit->range_m - d.norm()) < 0.01;
}

bool camera_sees_target(const Scenario& s, const TriangleTarget& target, const Mat4& T_o_from_c) {
  const auto T_c_from_o = Transform<frame::o, frame::c>::from_matrix(T_o_from_c, "T_o_from_c").inverse();
  const Vec3 centre = T_o_from_c.topRightCorner<3, 1>();
  const Vec2 incentre = (outer_corners(target)[0] + outer_corners(target)[1] + outer_corners(target)[2]) / 3.0;
  for (const Vec2& corner : outer_corners(target)) {
    const ImageProjection seen = project_into_image(s.camera, T_c_from_o, point_o(target, corner.x(), corner.y()));
    // The ideal pixel: views are drawn against the pinhole image; the margin absorbs the few pixels by which
    // the simulated distortion moves a corner.
    const Vec2& q = seen.q_ideal_px;
    if (seen.status == ProjectionStatus::behind_camera || q.x() < kImageMarginPx || q.y() < kImageMarginPx ||
        q.x() > s.camera.width_px - 1 - kImageMarginPx || q.y() > s.camera.height_px - 1 - kImageMarginPx) {
      return false;
    }
    const Vec2 inside = incentre + 0.97 * (corner - incentre);
    if (!target_is_first_hit(s.scene, centre, point_o(target, inside.x(), inside.y()))) return false;
  }
  return true;
}

// Where the scan plane (y_l = 0) crosses the segment a–b (in l), if it does.
std::optional<Vec3> plane_crossing_l(const Vec3& a_l, const Vec3& b_l) {
  if ((a_l.y() > 0.0) == (b_l.y() > 0.0)) return std::nullopt;
  return a_l + (a_l.y() / (a_l.y() - b_l.y())) * (b_l - a_l);
}

bool laser_sees_both_legs(const Scenario& s, const TriangleTarget& target, const Mat4& T_o_from_l) {
  const Mat4 T_l_from_o = inverse_transform(T_o_from_l);
  const auto corners = black_corners(target);
  const auto in_l = [&](const Vec2& c) {
    const Vec3 p = point_o(target, c.x(), c.y());
    return Vec3(T_l_from_o.topLeftCorner<3, 3>() * p + T_l_from_o.topRightCorner<3, 1>());
  };
  if (plane_crossing_l(in_l(corners[0]), in_l(corners[1]))) return false;  // the base must stay below the plane
  const double half_fov = -s.laser.first_beam_angle_rad - kBeamAngleMarginRad;
  for (int leg = 0; leg < 2; ++leg) {
    const auto crossing = plane_crossing_l(in_l(corners[static_cast<std::size_t>(leg)]), in_l(corners[2]));
    if (!crossing || crossing->z() <= 0.0) return false;
    if (std::abs(std::atan2(crossing->x(), crossing->z())) > half_fov || crossing->norm() > s.laser.max_range_m) {
      return false;
    }
    const Vec3 crossing_o = T_o_from_l.topLeftCorner<3, 3>() * *crossing + T_o_from_l.topRightCorner<3, 1>();
    if (!target_is_first_hit(s.scene, T_o_from_l.topRightCorner<3, 1>(), crossing_o)) return false;
  }
  return true;
}

}  // namespace

void resolve_target_views(Scenario& s, Rng& rng) {
  if (!s.target_views) return;
  const TargetViews& v = *s.target_views;
  const TriangleTarget& target = s.scene.targets.front();
  const Mat4 T_l_from_b = inverse_transform(s.truth.T_b_from_l());
  s.trajectory.stations.clear();
  constexpr int kAttemptsPerView = 5000;
  for (int k = 0; k < v.count; ++k) {
    bool found = false;
    for (int attempt = 0; attempt < kAttemptsPerView && !found; ++attempt) {
      const Mat4 T_o_from_l = candidate_laser_pose(target, v, rng);
      const Mat4 T_o_from_b = T_o_from_l * T_l_from_b;
      if (!laser_sees_both_legs(s, target, T_o_from_l) || !camera_sees_target(s, target, T_o_from_b * s.truth.T_b_from_c)) {
        continue;
      }
      const PoseAtTime pose{T_o_from_b.topRightCorner<3, 1>(), euler_from_rotation(T_o_from_b.topLeftCorner<3, 3>()).euler};
      s.trajectory.stations.push_back(Station{k * v.dwell_s, pose});
      found = true;
    }
    if (!found) {
      throw InvalidArgument("target_views", "no rig pose out of " + std::to_string(kAttemptsPerView) +
                                                " shows the whole target to both sensors; widen the ranges");
    }
  }
}

}  // namespace fovx::sim
