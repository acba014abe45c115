#pragma once
// The simulator's world (docs/simulator.md): analytic primitives in the local world frame o (NED,
// so "up" is −z), each with a material that the laser sees as a remission ρ (Table 2.1) and the camera
// as a grey level. A ray cast returns the first surface hit, its normal and its material.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fovx/geometry/types.hpp"
#include "fovx/sim/photo_texture.hpp"

namespace fovx::sim {

/// A grey-level pattern on a surface, in the surface's own metric coordinates.
struct Texture {
  enum class Pattern { uniform, noise, checker, stripes, photo };
  Pattern pattern = Pattern::uniform;
  double period_m = 1.0;  ///< cell size of the noise lattice, the checker or the stripes; the photo's side
  double contrast = 0.0;  ///< relative grey-level modulation, [0, 1]; for a photo, the share of its spread
  /// The photograph of a photo pattern; none in a scene read back from a dataset's truth, which keeps the
  /// geometry and materials only (its photographs are the scenario's files).
  std::shared_ptr<const PhotoTexture> photo;
};

struct Material {
  std::string name;
  double remission = 0.5;           ///< ρ for the laser (Table 2.1; > 1 for directed reflection)
  double albedo = 0.5;              ///< grey level of a fully lit surface for the camera, [0, 1]
  std::optional<double> luminance;  ///< a fixed grey level, unshaded: light shining through (flags)
  Texture texture;
  unsigned texture_seed = 0;  ///< decorrelates the noise of different materials
};

/// One undulation of a ground's relief: amplitude·sin(k·(n, e) + phase), m down, with the wave vector
/// k = (2π/wavelength)·(cos θ, sin θ) for the direction θ (from north towards east) the crests follow
/// one another in.
struct GroundUndulation {
  double amplitude_m = 0.0;
  Vec2 wave_vector_rad_per_m = Vec2::Zero();
  double phase_rad = 0.0;
};

GroundUndulation ground_undulation(double amplitude_m, double wavelength_m, double direction_rad, double phase_rad);

/// The ground: z_o = down_at(n, e) = down_m + Σ undulations (a long wavelength stands for a slope
/// within the scene); without undulations the horizontal plane z_o = down_m.
struct GroundPlane {
  double down_m = 0.0;
  int material = 0;
  std::vector<GroundUndulation> undulations;
  bool is_flat() const { return undulations.empty(); }
  /// The relief's largest departure from down_m: Σ |amplitude|.
  double relief_bound_m() const;
  /// A bound on the relief's slope: Σ |amplitude|·|k| (rad, for gentle slopes).
  double steepest_slope() const;
  /// The shortest wavelength 2π/|k| of its undulations; +∞ without any.
  double shortest_wavelength_m() const;
};

/// The ground's z_o below the point (north_m, east_m).
double ground_down_at(const GroundPlane& ground, double north_m, double east_m);

/// A box turned by yaw about the vertical.
struct Box {
  Vec3 center_o_m = Vec3::Zero();
  Vec3 half_size_m = Vec3::Constant(0.5);
  double yaw_rad = 0.0;
  int material = 0;
};

/// Boxes tested together behind one bounding box (a fence of thin bars).
struct BoxGroup {
  std::vector<Box> boxes;
  Vec3 bound_min_o_m = Vec3::Zero();
  Vec3 bound_max_o_m = Vec3::Zero();
};

/// A vertical cylinder standing on base_o_m (its lowest point, NED) with its top height_m above.
struct VerticalCylinder {
  Vec3 base_o_m = Vec3::Zero();
  double radius_m = 0.05;
  double height_m = 1.0;
  int material = 0;
};

/// A thin rectangle centre ± half_u ± half_v, seen from both sides. On the ground (a measuring tape), it
/// is the part of the ground below its outline, following the relief: half_u, half_v horizontal.
struct Patch {
  Vec3 center_o_m = Vec3::Zero();
  Vec3 half_u_o_m = Vec3::UnitX();
  Vec3 half_v_o_m = Vec3::UnitY();
  int material = 0;
  bool on_ground = false;
};

/// The calibration target of Fig. 3.7 in its own frame t: x along the base, y towards the apex,
/// z the normal towards the sensors; origin at the midpoint of the black triangle's base.
struct TriangleTarget {
  Mat4 T_o_from_t = Mat4::Identity();
  double base_m = 0.8;           ///< black isosceles triangle: base width
  double height_m = 0.8;         ///< and height
  double border_m = 0.05;        ///< white border around it
  double strip_width_m = 0.002;  ///< reflector strips on both legs, inside the black triangle
  int checker_rows = 4, checker_cols = 4;
  double checker_square_m = 0.04;
  double checker_center_y_m = 0.2;
  int black = 0, white = 0, reflector = 0;
};

/// Sky brightness for camera rays that hit nothing, blended by elevation.
struct Sky {
  double horizon_grey = 0.85;
  double zenith_grey = 0.6;
};

/// Diffuse lighting: grey = albedo·texture·(ambient + (1 − ambient)·max(0, n·s)).
struct Lighting {
  Vec3 sun_direction_o = Vec3(-0.3, 0.2, -0.93).normalized();  ///< towards the sun
  double ambient = 0.4;
};

struct Scene {
  std::vector<Material> materials;
  std::vector<GroundPlane> grounds;
  std::vector<Box> boxes;
  std::vector<BoxGroup> box_groups;
  std::vector<VerticalCylinder> cylinders;
  std::vector<Patch> patches;
  std::vector<TriangleTarget> targets;
  Sky sky;
  Lighting lighting;
};

struct Ray {
  Vec3 origin_o_m = Vec3::Zero();
  Vec3 direction_o = Vec3::UnitZ();  ///< unit length
};

struct SurfaceHit {
  double range_m = 0.0;
  Vec3 normal_o = Vec3::UnitZ();  ///< unit, turned towards the ray's origin
  int material = 0;
  Vec2 surface_m = Vec2::Zero();  ///< texture coordinates
};

/// The first surface along the ray within (0, max_range_m], or nullopt.
std::optional<SurfaceHit> first_hit(const Scene& scene, const Ray& ray, double max_range_m);

/// What one pixel sees of a surface: across its line of sight range/f, along it range/(f·|cos|) of the
/// incidence. Zero: a point.
struct PixelFootprint {
  double across_m = 0.0;
  double along_m = 0.0;
};

/// Grey-level factor of a texture at surface coordinates (1 for a uniform surface), in [1 − c, 1 + c] for
/// the drawn patterns, averaged over a pixel's footprint on the surface. The noise's contrast falls as
/// period_m/along_m once the footprint spans several lattice cells (the mean of (footprint/period)²
/// independent cells); a photo gives its measured spread at the footprint's area, drawn anew for every
/// square of the footprint's width (pixels side by side see different grass).
double texture_factor(const Texture& texture, unsigned seed, const Vec2& surface_m, const PixelFootprint& footprint = {});

/// Camera grey level in [0, 1] of a surface hit lit by the scene's lighting, its texture averaged over a
/// pixel's footprint (none: at the point hit).
double shaded_grey(const Scene& scene, const SurfaceHit& hit, const PixelFootprint& footprint = {});

/// Camera grey level in [0, 1] of the sky in direction d (unit, o).
double sky_grey(const Sky& sky, const Vec3& direction_o);

/// An axis-aligned box around one object of a scene, named by its kind and material ("box (plaster)").
/// A ground is the slab of its relief (zero thickness when flat), unbounded north and east.
struct ObjectBounds {
  std::string name;
  Vec3 min_o_m = Vec3::Zero();
  Vec3 max_o_m = Vec3::Zero();
};

/// The bounds of every ground, box, fence, cylinder and patch of the scene, in that order (targets are
/// left out: they belong to calibration).
std::vector<ObjectBounds> object_bounds(const Scene& scene);

/// The boxes of a fence from start to end: posts every post_spacing_m and bar_count horizontal bars.
struct FenceLayout {
  Vec3 start_o_m = Vec3::Zero();  ///< on the ground
  Vec3 end_o_m = Vec3::UnitY();
  double height_m = 1.2;
  double post_spacing_m = 2.0;
  double post_width_m = 0.08;
  int bar_count = 3;
  double bar_thickness_m = 0.03;
  int material = 0;
};
/// The most spans (posts − 1) a fence may have: a spacing far below its length is refused.
constexpr double kMaxFenceSpans = 100000.0;
/// The fence's boxes; more than kMaxFenceSpans spans are an InvalidArgument naming post_spacing_m.
BoxGroup fence_boxes(const FenceLayout& layout);

}  // namespace fovx::sim
