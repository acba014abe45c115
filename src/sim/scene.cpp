#include "sim/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/invalid_argument.hpp"
#include "core/random.hpp"


namespace fovx::sim {
namespace {

constexpr double kMinRange = 1e-9;  // a surface at the ray's own origin is not a hit

struct Candidate {
  double range_m = std::numeric_limits<double>::infinity();
  SurfaceHit hit;
  void offer(double range_m, const Vec3& normal, int material, const Vec2& uv, const Vec3& direction) {
    if (!(range_m > kMinRange) || range_m >= this->range_m) return;
    this->range_m = range_m;
    hit.range_m = range_m;
    hit.normal_o = normal.dot(direction) > 0.0 ? Vec3(-normal) : normal;
    hit.material = material;
    hit.surface_m = uv;
  }
};

void intersect_ground(const GroundPlane& g, const Ray& ray, Candidate& best) {
  const double dz = ray.direction_o.z();
  if (dz == 0.0) return;
  const double range = (g.down_m - ray.origin_o_m.z()) / dz;
  const Vec3 p = ray.origin_o_m + range * ray.direction_o;
  best.offer(range, -Vec3::UnitZ(), g.material, Vec2(p.x(), p.y()), ray.direction_o);
}

// Slab test in the box frame; returns the entry (or, from inside, the exit) range and face axis.
bool slab_range(const Vec3& origin, const Vec3& direction, const Vec3& lo, const Vec3& hi, double& range,
                int& axis, double& sign) {
  double t_near = -std::numeric_limits<double>::infinity(), t_far = std::numeric_limits<double>::infinity();
  int near_axis = 0, far_axis = 0;
  for (int i = 0; i < 3; ++i) {
    if (direction[i] == 0.0) {
      if (origin[i] < lo[i] || origin[i] > hi[i]) return false;
      continue;
    }
    double t0 = (lo[i] - origin[i]) / direction[i], t1 = (hi[i] - origin[i]) / direction[i];
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_near) { t_near = t0; near_axis = i; }
    if (t1 < t_far) { t_far = t1; far_axis = i; }
    if (t_near > t_far) return false;
  }
  if (t_far <= kMinRange) return false;
  const bool from_outside = t_near > kMinRange;
  range = from_outside ? t_near : t_far;
  axis = from_outside ? near_axis : far_axis;
  sign = direction[axis] > 0.0 ? -1.0 : 1.0;
  if (!from_outside) sign = -sign;
  return true;
}

void intersect_box(const Box& box, const Ray& ray, Candidate& best) {
  const double c = std::cos(box.yaw_rad), s = std::sin(box.yaw_rad);
  const auto to_box = [&](const Vec3& v) { return Vec3(c * v.x() + s * v.y(), -s * v.x() + c * v.y(), v.z()); };
  const Vec3 origin = to_box(ray.origin_o_m - box.center_o_m);
  const Vec3 direction = to_box(ray.direction_o);
  double range = 0.0, sign = 1.0;
  int axis = 0;
  if (!slab_range(origin, direction, -box.half_size_m, box.half_size_m, range, axis, sign)) return;
  Vec3 normal_box = Vec3::Zero();
  normal_box[axis] = sign;
  const Vec3 normal(c * normal_box.x() - s * normal_box.y(), s * normal_box.x() + c * normal_box.y(), normal_box.z());
  const Vec3 p = origin + range * direction;
  const Vec2 uv(p[(axis + 1) % 3], p[(axis + 2) % 3]);
  best.offer(range, normal, box.material, uv, ray.direction_o);
}

bool hits_bound(const BoxGroup& group, const Ray& ray, double max_range_m) {
  const Vec3& o = ray.origin_o_m;
  if ((o.array() >= group.bound_min_o_m.array()).all() && (o.array() <= group.bound_max_o_m.array()).all()) return true;
  double range = 0.0, sign = 1.0;
  int axis = 0;
  return slab_range(ray.origin_o_m, ray.direction_o, group.bound_min_o_m, group.bound_max_o_m, range, axis, sign) &&
         range <= max_range_m;
}

void intersect_cylinder(const VerticalCylinder& cyl, const Ray& ray, Candidate& best) {
  const double z_bottom = cyl.base_o_m.z(), z_top = cyl.base_o_m.z() - cyl.height_m;
  const Eigen::Vector2d o(ray.origin_o_m.x() - cyl.base_o_m.x(), ray.origin_o_m.y() - cyl.base_o_m.y());
  const Eigen::Vector2d d(ray.direction_o.x(), ray.direction_o.y());
  const double a = d.squaredNorm();
  if (a > 0.0) {
    const double b = o.dot(d), c = o.squaredNorm() - cyl.radius_m * cyl.radius_m;
    const double disc = b * b - a * c;
    if (disc >= 0.0) {
      for (const double range : {(-b - std::sqrt(disc)) / a, (-b + std::sqrt(disc)) / a}) {
        const double z = ray.origin_o_m.z() + range * ray.direction_o.z();
        if (z < z_top || z > z_bottom) continue;
        const Eigen::Vector2d q = o + range * d;
        best.offer(range, Vec3(q.x(), q.y(), 0.0) / cyl.radius_m, cyl.material,
                   Vec2(std::atan2(q.y(), q.x()) * cyl.radius_m, z), ray.direction_o);
      }
    }
  }
  if (ray.direction_o.z() == 0.0) return;
  for (const double z_cap : {z_top, z_bottom}) {
    const double range = (z_cap - ray.origin_o_m.z()) / ray.direction_o.z();
    const Eigen::Vector2d q = o + range * d;
    if (q.squaredNorm() <= cyl.radius_m * cyl.radius_m) {
      best.offer(range, Vec3::UnitZ(), cyl.material, q, ray.direction_o);
    }
  }
}

// Intersection with the plane through centre spanned by half_u, half_v: (range, u, v) with u, v in
// units of the half axes.
bool plane_coordinates(const Vec3& center, const Vec3& half_u, const Vec3& half_v, const Ray& ray, double& range,
                       double& u, double& v, Vec3& normal) {
  normal = half_u.cross(half_v);
  const double denom = normal.dot(ray.direction_o);
  if (denom == 0.0) return false;
  range = normal.dot(center - ray.origin_o_m) / denom;
  const Vec3 r = ray.origin_o_m + range * ray.direction_o - center;
  u = r.dot(half_u) / half_u.squaredNorm();
  v = r.dot(half_v) / half_v.squaredNorm();
  normal.normalize();
  return true;
}

void intersect_patch(const Patch& patch, const Ray& ray, Candidate& best) {
  double range = 0.0, u = 0.0, v = 0.0;
  Vec3 normal;
  if (!plane_coordinates(patch.center_o_m, patch.half_u_o_m, patch.half_v_o_m, ray, range, u, v, normal)) return;
  if (std::abs(u) > 1.0 || std::abs(v) > 1.0) return;
  best.offer(range, normal, patch.material, Vec2(u * patch.half_u_o_m.norm(), v * patch.half_v_o_m.norm()),
             ray.direction_o);
}

// Which material of the target lies at (x, y) in t, or −1 outside its outline.
int target_material_at(const TriangleTarget& t, double x, double y) {
  const double half = 0.5 * t.base_m;
  const double leg_length = std::hypot(half, t.height_m);
  // Signed distances to the three edges of the black triangle, positive inside.
  const double d_base = y;
  const double d_left = (t.height_m * (x + half) - half * y) / leg_length;
  const double d_right = (t.height_m * (half - x) - half * y) / leg_length;
  if (std::min({d_base, d_left, d_right}) < -t.border_m) return -1;
  if (std::min({d_base, d_left, d_right}) < 0.0) return t.white;
  if (d_left < t.strip_width_m || d_right < t.strip_width_m) return t.reflector;
  const double cx = x / t.checker_square_m + 0.5 * t.checker_cols;
  const double cy = (y - t.checker_center_y_m) / t.checker_square_m + 0.5 * t.checker_rows;
  if (cx >= 0.0 && cx < t.checker_cols && cy >= 0.0 && cy < t.checker_rows) {
    return (static_cast<int>(cx) + static_cast<int>(cy)) % 2 == 0 ? t.white : t.black;
  }
  return t.black;
}

void intersect_target(const TriangleTarget& t, const Ray& ray, Candidate& best) {
  const Mat3 R = t.T_o_from_t.topLeftCorner<3, 3>();
  const Vec3 origin = R.transpose() * (ray.origin_o_m - t.T_o_from_t.topRightCorner<3, 1>());
  const Vec3 direction = R.transpose() * ray.direction_o;
  if (direction.z() == 0.0) return;
  const double range = -origin.z() / direction.z();
  const Vec3 p = origin + range * direction;
  const int material = target_material_at(t, p.x(), p.y());
  if (material < 0) return;
  best.offer(range, R.col(2), material, Vec2(p.x(), p.y()), ray.direction_o);
}

double lattice_value(long long i, long long j, unsigned seed) {
  const std::uint64_t h =
      mixed_bits(static_cast<std::uint64_t>(i) * 0x100000001b3ULL ^ mixed_bits(static_cast<std::uint64_t>(j) + seed));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

// Smoothly interpolated lattice noise in [0, 1].
double value_noise(double x, double y, unsigned seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto i = static_cast<long long>(fx), j = static_cast<long long>(fy);
  const double tx = x - fx, ty = y - fy;
  const double sx = tx * tx * (3 - 2 * tx), sy = ty * ty * (3 - 2 * ty);
  const double a = lattice_value(i, j, seed), b = lattice_value(i + 1, j, seed);
  const double c = lattice_value(i, j + 1, seed), d = lattice_value(i + 1, j + 1, seed);
  return (a + sx * (b - a)) + sy * ((c + sx * (d - c)) - (a + sx * (b - a)));
}

}  // namespace

std::optional<SurfaceHit> first_hit(const Scene& scene, const Ray& ray, double max_range_m) {
  Candidate best;
  best.range_m = max_range_m;
  for (const auto& g : scene.grounds) intersect_ground(g, ray, best);
  for (const auto& b : scene.boxes) intersect_box(b, ray, best);
  for (const auto& group : scene.box_groups) {
    if (!hits_bound(group, ray, best.range_m)) continue;
    for (const auto& b : group.boxes) intersect_box(b, ray, best);
  }
  for (const auto& c : scene.cylinders) intersect_cylinder(c, ray, best);
  for (const auto& p : scene.patches) intersect_patch(p, ray, best);
  for (const auto& t : scene.targets) intersect_target(t, ray, best);
  if (best.range_m >= max_range_m) return std::nullopt;
  return best.hit;
}

double texture_factor(const Texture& texture, unsigned seed, const Vec2& surface_m) {
  const double x = surface_m.x() / texture.period_m, y = surface_m.y() / texture.period_m;
  switch (texture.pattern) {
    case Texture::Pattern::uniform:
      return 1.0;
    case Texture::Pattern::noise: {
      const double n = 0.5 * value_noise(x, y, seed) + 0.3 * value_noise(2.3 * x, 2.3 * y, seed + 1) +
                       0.2 * value_noise(5.1 * x, 5.1 * y, seed + 2);
      return 1.0 + texture.contrast * (2.0 * n - 1.0);
    }
    case Texture::Pattern::checker: {
      const bool even = (static_cast<long long>(std::floor(x)) + static_cast<long long>(std::floor(y))) % 2 == 0;
      return even ? 1.0 + texture.contrast : 1.0 - texture.contrast;
    }
    case Texture::Pattern::stripes:
      return static_cast<long long>(std::floor(x)) % 2 == 0 ? 1.0 + texture.contrast : 1.0 - texture.contrast;
  }
  return 1.0;
}

double shaded_grey(const Scene& scene, const SurfaceHit& hit) {
  const Material& m = scene.materials[static_cast<std::size_t>(hit.material)];
  if (m.luminance) return *m.luminance;
  const double sun = std::max(0.0, hit.normal_o.dot(scene.lighting.sun_direction_o));
  const double light = scene.lighting.ambient + (1.0 - scene.lighting.ambient) * sun;
  return std::clamp(m.albedo * texture_factor(m.texture, m.texture_seed, hit.surface_m) * light, 0.0, 1.0);
}

double sky_grey(const Sky& sky, const Vec3& direction_o) {
  const double elevation = std::clamp(-direction_o.z(), 0.0, 1.0);
  return sky.horizon_grey + (sky.zenith_grey - sky.horizon_grey) * std::sqrt(elevation);
}

BoxGroup fence_boxes(const FenceLayout& f) {
  BoxGroup group;
  const Vec3 along = f.end_o_m - f.start_o_m;
  const double length = along.norm();
  const double yaw = std::atan2(along.y(), along.x());
  const double spans = std::ceil(length / f.post_spacing_m);
  if (!(spans <= kMaxFenceSpans)) throw InvalidArgument("post_spacing_m", "gives more than 100 000 spans between posts");
  const int posts = std::max(2, 1 + static_cast<int>(spans));
  for (int i = 0; i < posts; ++i) {
    const Vec3 foot = f.start_o_m + along * (static_cast<double>(i) / (posts - 1));
    group.boxes.push_back(Box{foot - Vec3(0, 0, 0.5 * f.height_m),
                              Vec3(0.5 * f.post_width_m, 0.5 * f.post_width_m, 0.5 * f.height_m), yaw, f.material});
  }
  for (int k = 1; k <= f.bar_count; ++k) {
    const double up = f.height_m * k / (f.bar_count + 0.5);
    const Vec3 middle = 0.5 * (f.start_o_m + f.end_o_m) - Vec3(0, 0, up);
    group.boxes.push_back(
        Box{middle, Vec3(0.5 * length, 0.5 * f.bar_thickness_m, 0.5 * f.bar_thickness_m), yaw, f.material});
  }
  group.bound_min_o_m = Vec3::Constant(std::numeric_limits<double>::infinity());
  group.bound_max_o_m = -group.bound_min_o_m;
  for (const Box& b : group.boxes) {
    const double reach = std::hypot(b.half_size_m.x(), b.half_size_m.y());
    group.bound_min_o_m = group.bound_min_o_m.cwiseMin(b.center_o_m - Vec3(reach, reach, b.half_size_m.z()));
    group.bound_max_o_m = group.bound_max_o_m.cwiseMax(b.center_o_m + Vec3(reach, reach, b.half_size_m.z()));
  }
  return group;
}

std::vector<ObjectBounds> object_bounds(const Scene& scene) {
  const auto named = [&](const char* kind, int material) { return std::string(kind) + " (" + scene.materials[static_cast<std::size_t>(material)].name + ")"; };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<ObjectBounds> bounds;
  for (const GroundPlane& g : scene.grounds) bounds.push_back({named("ground", g.material), Vec3(-inf, -inf, g.down_m), Vec3(inf, inf, g.down_m)});
  for (const Box& b : scene.boxes) {
    const double c = std::abs(std::cos(b.yaw_rad)), s = std::abs(std::sin(b.yaw_rad));
    const Vec3 half(c * b.half_size_m.x() + s * b.half_size_m.y(), s * b.half_size_m.x() + c * b.half_size_m.y(), b.half_size_m.z());
    bounds.push_back({named("box", b.material), b.center_o_m - half, b.center_o_m + half});
  }
  for (const BoxGroup& g : scene.box_groups) {
    bounds.push_back({named("fence", g.boxes.empty() ? 0 : g.boxes.front().material), g.bound_min_o_m, g.bound_max_o_m});
  }
  for (const VerticalCylinder& c : scene.cylinders) {
    const Vec3 r(c.radius_m, c.radius_m, 0.0);
    bounds.push_back({named("cylinder", c.material), c.base_o_m - r - Vec3(0, 0, c.height_m), c.base_o_m + r});
  }
  for (const Patch& p : scene.patches) {
    const Vec3 half = p.half_u_o_m.cwiseAbs() + p.half_v_o_m.cwiseAbs();
    bounds.push_back({named("patch", p.material), p.center_o_m - half, p.center_o_m + half});
  }
  return bounds;
}

}  // namespace fovx::sim
