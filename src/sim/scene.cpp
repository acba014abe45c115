#include "fovx/sim/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/random.hpp"

namespace fovx::sim {
namespace {

constexpr double kMinRange = 1e-9;         // a surface at the ray's own origin is not a hit
constexpr double kMaxReliefMarch_m = 1e4;  // a ray grazing a relief is followed this far at most

struct Candidate {
  double range_m = std::numeric_limits<double>::infinity();
  SurfaceHit hit;
  void offer(double offered_range_m, const Vec3& normal, int material, const Vec2& uv, const Vec3& direction) {
    if (!(offered_range_m > kMinRange) || offered_range_m >= range_m) return;
    range_m = offered_range_m;
    hit.range_m = range_m;
    hit.normal_o = normal.dot(direction) > 0.0 ? Vec3(-normal) : normal;
    hit.material = material;
    hit.surface_m = uv;
  }
};

void intersect_flat_ground(const GroundPlane& g, const Ray& ray, Candidate& best) {
  const double dz = ray.direction_o.z();
  if (dz == 0.0) return;
  const double range = (g.down_m - ray.origin_o_m.z()) / dz;
  const Vec3 p = ray.origin_o_m + range * ray.direction_o;
  best.offer(range, -Vec3::UnitZ(), g.material, Vec2(p.x(), p.y()), ray.direction_o);
}

// The ray's height above the relief at range t (negative below ground), its rate of change along the
// ray and the relief's gradient there (∂z_o/∂n, ∂z_o/∂e).
struct HeightAt {
  double height_m = 0.0;
  double rate = 0.0;
  Vec2 gradient = Vec2::Zero();
};

HeightAt height_above_ground(const GroundPlane& g, const Ray& ray, double t) {
  const Vec3 p = ray.origin_o_m + t * ray.direction_o;
  HeightAt h{g.down_m - p.z(), 0.0, Vec2::Zero()};
  for (const GroundUndulation& u : g.undulations) {
    const double phase = u.wave_vector_rad_per_m.dot(Vec2(p.x(), p.y())) + u.phase_rad;
    h.height_m += u.amplitude_m * std::sin(phase);
    h.gradient += u.amplitude_m * std::cos(phase) * u.wave_vector_rad_per_m;
  }
  h.rate = h.gradient.dot(Vec2(ray.direction_o.x(), ray.direction_o.y())) - ray.direction_o.z();
  return h;
}

// A range bracketing the crossing: the ray above the relief at t_above, on or under it at t_below; and
// where to start looking.
struct Bracket {
  double t_above, t_below, t_start;
};

struct Crossing {
  double t = 0.0;
  Vec2 gradient = Vec2::Zero();
};

// The crossing to within a nanometre by Newton's steps, kept inside the bracket (a step leaving it
// bisects instead): three or four evaluations, since the relief is smooth within it.
Crossing crossing_in(const GroundPlane& g, const Ray& ray, Bracket b) {
  double t = b.t_start;
  HeightAt h;
  for (int i = 0; i < 60; ++i) {
    h = height_above_ground(g, ray, t);
    (h.height_m > 0.0 ? b.t_above : b.t_below) = t;
    const double newton = h.rate != 0.0 ? t - h.height_m / h.rate : t;
    if (std::abs(newton - t) < 1e-9 || b.t_below - b.t_above < 1e-9) break;
    t = newton > b.t_above && newton < b.t_below ? newton : 0.5 * (b.t_above + b.t_below);
  }
  return Crossing{t, h.gradient};
}

// The ranges over which the ray is within the relief's slab down_m ± relief_bound_m, where alone it
// can meet the relief; false when it never is.
bool relief_slab(const GroundPlane& g, const Ray& ray, double max_range_m, double& t_lo, double& t_hi) {
  const double plane_0 = g.down_m - ray.origin_o_m.z(), plane_1 = -ray.direction_o.z();
  const double bound = g.relief_bound_m() + 1e-9;  // a crest touching the slab's face still counts
  t_lo = 0.0;
  t_hi = std::min(max_range_m, kMaxReliefMarch_m);
  if (plane_1 != 0.0) {
    const double a = (-bound - plane_0) / plane_1, b = (bound - plane_0) / plane_1;
    t_lo = std::max(t_lo, std::min(a, b));
    t_hi = std::min(t_hi, std::max(a, b));
  } else if (std::abs(plane_0) > bound) {
    return false;
  }
  return t_lo < t_hi;
}

// The first sign change of the height within the slab. A ray that sinks faster than any slope of the
// relief can rise has one crossing at most, bracketed by the slab's faces (above the top one, under the
// bottom one): Newton starts where it meets down_m. A grazing ray is marched: a step is at least a
// sixteenth of the shortest wavelength (a crest is not stepped over: the relief is gentle) and longer
// where the height above the relief, divided by the fastest it can change along the ray, allows: no
// crossing lies closer than that.
void intersect_relief_ground(const GroundPlane& g, const Ray& ray, Candidate& best) {
  double t_lo = 0.0, t_hi = 0.0;
  if (!relief_slab(g, ray, best.range_m, t_lo, t_hi)) return;
  const double shortest = std::min(g.shortest_wavelength_m(), kMaxReliefMarch_m), steepest = g.steepest_slope();
  const Vec3& d = ray.direction_o;
  const double horizontal = std::hypot(d.x(), d.y());
  const auto offer = [&](const Crossing& c) {
    const Vec3 p = ray.origin_o_m + c.t * d;
    best.offer(c.t, Vec3(c.gradient.x(), c.gradient.y(), -1.0).normalized(), g.material, Vec2(p.x(), p.y()), d);
  };
  const bool single_crossing = d.z() > steepest * horizontal && t_hi < best.range_m;
  const auto newton_from_flat = [&] {
    const double t_flat = (g.down_m - ray.origin_o_m.z()) / d.z();
    offer(crossing_in(g, ray, Bracket{t_lo, t_hi, std::clamp(t_flat, t_lo, t_hi)}));
  };
  if (single_crossing && t_lo > 0.0) return newton_from_flat();  // enters through the top face, above the relief
  // From inside the slab, or through its bottom face, the ray may start under the ground or meet the
  // relief from below.
  double h0 = height_above_ground(g, ray, t_lo).height_m;
  if (h0 <= 0.0) return;
  if (single_crossing) return newton_from_flat();
  const double min_step = horizontal == 0.0 ? t_hi - t_lo : shortest / 16.0 / horizontal;
  const double fastest_change = steepest * horizontal + std::abs(d.z());
  double t0 = t_lo;
  while (t0 < t_hi) {
    const double t1 = std::min(t0 + std::max(min_step, h0 / fastest_change), t_hi);
    const double h1 = height_above_ground(g, ray, t1).height_m;
    if (h1 <= 0.0) {
      offer(crossing_in(g, ray, Bracket{t0, t1, t0 - h0 * (t1 - t0) / (h1 - h0)}));
      return;
    }
    t0 = t1;
    h0 = h1;
  }
}

void intersect_ground(const GroundPlane& g, const Ray& ray, Candidate& best) {
  if (g.is_flat()) {
    intersect_flat_ground(g, ray, best);
  } else {
    intersect_relief_ground(g, ray, best);
  }
}

// Slab test in the box frame; returns the entry (or, from inside, the exit) range and face axis.
bool slab_range(const Vec3& origin, const Vec3& direction, const Vec3& lo, const Vec3& hi, double& range, int& axis, double& sign) {
  double t_near = -std::numeric_limits<double>::infinity(), t_far = std::numeric_limits<double>::infinity();
  int near_axis = 0, far_axis = 0;
  for (int i = 0; i < 3; ++i) {
    if (direction[i] == 0.0) {
      if (origin[i] < lo[i] || origin[i] > hi[i]) return false;
      continue;
    }
    double t0 = (lo[i] - origin[i]) / direction[i], t1 = (hi[i] - origin[i]) / direction[i];
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_near) {
      t_near = t0;
      near_axis = i;
    }
    if (t1 < t_far) {
      t_far = t1;
      far_axis = i;
    }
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
  return slab_range(ray.origin_o_m, ray.direction_o, group.bound_min_o_m, group.bound_max_o_m, range, axis, sign) && range <= max_range_m;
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
        best.offer(range, Vec3(q.x(), q.y(), 0.0) / cyl.radius_m, cyl.material, Vec2(std::atan2(q.y(), q.x()) * cyl.radius_m, z),
                   ray.direction_o);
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
bool plane_coordinates(const Vec3& center, const Vec3& half_u, const Vec3& half_v, const Ray& ray, double& range, double& u, double& v,
                       Vec3& normal) {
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
  best.offer(range, normal, patch.material, Vec2(u * patch.half_u_o_m.norm(), v * patch.half_v_o_m.norm()), ray.direction_o);
}

// A patch lying on the ground follows its relief: a ground hit inside the patch's outline seen from
// above takes the patch's material and coordinates.
void drape_patch(const Patch& patch, const Ray& ray, SurfaceHit& hit) {
  const Vec3 r = ray.origin_o_m + hit.range_m * ray.direction_o - patch.center_o_m;
  const Vec2 rel(r.x(), r.y());
  const Vec2 half_u(patch.half_u_o_m.x(), patch.half_u_o_m.y()), half_v(patch.half_v_o_m.x(), patch.half_v_o_m.y());
  const double u = rel.dot(half_u) / half_u.squaredNorm(), v = rel.dot(half_v) / half_v.squaredNorm();
  if (std::abs(u) > 1.0 || std::abs(v) > 1.0) return;
  hit.material = patch.material;
  hit.surface_m = Vec2(u * patch.half_u_o_m.norm(), v * patch.half_v_o_m.norm());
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
  const std::uint64_t h = mixed_bits(static_cast<std::uint64_t>(i) * 0x100000001b3ULL ^ mixed_bits(static_cast<std::uint64_t>(j) + seed));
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

// A footprint's mean grey level relative to the photograph's mean, minus 1: drawn with the photograph's
// spread at that footprint, one draw per square of a lattice on the surface whose side is the largest
// power-of-two multiple of a texel within the footprint, so that neighbouring pixels see independent
// means as they would of detail finer than themselves. The side steps by octaves: a side that followed
// each pixel's range would make a lattice that stretches with the range, whose index then advances by
// less than one from row to row of the ground, and rows would repeat each other's draw.
double photo_deviation(const PhotoTexture& photo, unsigned seed, const Vec2& surface_m, const PixelFootprint& footprint) {
  const double texels = std::max(footprint.across_m / photo.texel_m(), 1.0);
  const double cell_m = photo.texel_m() * std::exp2(std::floor(std::log2(texels)));
  const auto i = static_cast<long long>(std::floor(surface_m.x() / cell_m)), j = static_cast<long long>(std::floor(surface_m.y() / cell_m));
  const double u1 = lattice_value(i, j, seed), u2 = lattice_value(i, j, seed + 7919u);
  const double standard_normal = std::sqrt(-2.0 * std::log1p(-u1)) * std::cos(2.0 * std::numbers::pi * u2);
  return photo.relative_sd(std::sqrt(footprint.across_m * footprint.along_m)) * standard_normal;
}

}  // namespace

double GroundPlane::relief_bound_m() const {
  double sum = 0.0;
  for (const GroundUndulation& u : undulations) sum += std::abs(u.amplitude_m);
  return sum;
}

double GroundPlane::steepest_slope() const {
  double sum = 0.0;
  for (const GroundUndulation& u : undulations) sum += std::abs(u.amplitude_m) * u.wave_vector_rad_per_m.norm();
  return sum;
}

double GroundPlane::shortest_wavelength_m() const {
  double shortest = std::numeric_limits<double>::infinity();
  for (const GroundUndulation& u : undulations) shortest = std::min(shortest, 2.0 * std::numbers::pi / u.wave_vector_rad_per_m.norm());
  return shortest;
}

GroundUndulation ground_undulation(double amplitude_m, double wavelength_m, double direction_rad, double phase_rad) {
  return GroundUndulation{amplitude_m, (2.0 * std::numbers::pi / wavelength_m) * Vec2(std::cos(direction_rad), std::sin(direction_rad)),
                          phase_rad};
}

double ground_down_at(const GroundPlane& g, double north_m, double east_m) {
  double down = g.down_m;
  for (const GroundUndulation& u : g.undulations) {
    down += u.amplitude_m * std::sin(u.wave_vector_rad_per_m.dot(Vec2(north_m, east_m)) + u.phase_rad);
  }
  return down;
}

std::optional<SurfaceHit> first_hit(const Scene& scene, const Ray& ray, double max_range_m) {
  Candidate best;
  best.range_m = max_range_m;
  for (const auto& g : scene.grounds) intersect_ground(g, ray, best);
  const bool ground_hit = best.range_m < max_range_m;
  const double ground_range_m = best.range_m;
  for (const auto& b : scene.boxes) intersect_box(b, ray, best);
  for (const auto& group : scene.box_groups) {
    if (!hits_bound(group, ray, best.range_m)) continue;
    for (const auto& b : group.boxes) intersect_box(b, ray, best);
  }
  for (const auto& c : scene.cylinders) intersect_cylinder(c, ray, best);
  for (const auto& p : scene.patches) {
    if (!p.on_ground) intersect_patch(p, ray, best);
  }
  for (const auto& t : scene.targets) intersect_target(t, ray, best);
  if (best.range_m >= max_range_m) return std::nullopt;
  if (ground_hit && best.range_m == ground_range_m) {
    for (const auto& p : scene.patches) {
      if (p.on_ground) drape_patch(p, ray, best.hit);
    }
  }
  return best.hit;
}

double texture_factor(const Texture& texture, unsigned seed, const Vec2& surface_m, const PixelFootprint& footprint) {
  const double x = surface_m.x() / texture.period_m, y = surface_m.y() / texture.period_m;
  switch (texture.pattern) {
    case Texture::Pattern::uniform: return 1.0;
    case Texture::Pattern::noise: {
      const double n =
          0.5 * value_noise(x, y, seed) + 0.3 * value_noise(2.3 * x, 2.3 * y, seed + 1) + 0.2 * value_noise(5.1 * x, 5.1 * y, seed + 2);
      const double averaged = footprint.along_m > texture.period_m ? texture.period_m / footprint.along_m : 1.0;
      return 1.0 + texture.contrast * averaged * (2.0 * n - 1.0);
    }
    case Texture::Pattern::photo:
      return texture.photo ? 1.0 + texture.contrast * photo_deviation(*texture.photo, seed, surface_m, footprint) : 1.0;
    case Texture::Pattern::checker: {
      const bool even = (static_cast<long long>(std::floor(x)) + static_cast<long long>(std::floor(y))) % 2 == 0;
      return even ? 1.0 + texture.contrast : 1.0 - texture.contrast;
    }
    case Texture::Pattern::stripes: return static_cast<long long>(std::floor(x)) % 2 == 0 ? 1.0 + texture.contrast : 1.0 - texture.contrast;
  }
  return 1.0;
}

double shaded_grey(const Scene& scene, const SurfaceHit& hit, const PixelFootprint& footprint) {
  const Material& m = scene.materials[static_cast<std::size_t>(hit.material)];
  if (m.luminance) return *m.luminance;
  const double sun = std::max(0.0, hit.normal_o.dot(scene.lighting.sun_direction_o));
  const double light = scene.lighting.ambient + (1.0 - scene.lighting.ambient) * sun;
  return std::clamp(m.albedo * texture_factor(m.texture, m.texture_seed, hit.surface_m, footprint) * light, 0.0, 1.0);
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
    group.boxes.push_back(
        Box{foot - Vec3(0, 0, 0.5 * f.height_m), Vec3(0.5 * f.post_width_m, 0.5 * f.post_width_m, 0.5 * f.height_m), yaw, f.material});
  }
  for (int k = 1; k <= f.bar_count; ++k) {
    const double up = f.height_m * k / (f.bar_count + 0.5);
    const Vec3 middle = 0.5 * (f.start_o_m + f.end_o_m) - Vec3(0, 0, up);
    group.boxes.push_back(Box{middle, Vec3(0.5 * length, 0.5 * f.bar_thickness_m, 0.5 * f.bar_thickness_m), yaw, f.material});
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
  const auto named = [&](const char* kind, int material) {
    return std::string(kind) + " (" + scene.materials[static_cast<std::size_t>(material)].name + ")";
  };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<ObjectBounds> bounds;
  for (const GroundPlane& g : scene.grounds) {
    const double reach = g.relief_bound_m();
    bounds.push_back({named("ground", g.material), Vec3(-inf, -inf, g.down_m - reach), Vec3(inf, inf, g.down_m + reach)});
  }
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
  double relief_m = 0.0;
  for (const GroundPlane& g : scene.grounds) relief_m = std::max(relief_m, g.relief_bound_m());
  for (const Patch& p : scene.patches) {
    const Vec3 half = p.half_u_o_m.cwiseAbs() + p.half_v_o_m.cwiseAbs() + Vec3(0, 0, p.on_ground ? relief_m : 0.0);
    bounds.push_back({named("patch", p.material), p.center_o_m - half, p.center_o_m + half});
  }
  return bounds;
}

}  // namespace fovx::sim
