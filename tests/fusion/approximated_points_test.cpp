// spec: ALG-approximated-points
// A snapshot's polygons sampled from the camera on an equal-angle grid (§4.5.1).
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/fusion/approximated_points.hpp"
#include "support/cameras.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"
#include "support/tolerances.hpp"

using namespace fovx;
using fovx::test::max_abs_difference;

namespace {

// A wall z = depth whose polygon's ideal quadrilateral spans the pixels [u0, u1] × [v0, v1].
SurfacePolygon wall(double depth_m, double u0, double v0, double u1, double v1) {
  SurfacePolygon p{Plane{Vec3(0, 0, depth_m), Vec3::UnitX(), -Vec3::UnitY(), Vec3(0, 0, -1)}, {}};
  const Vec2 corners[4] = {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
  for (std::size_t k = 0; k < 4; ++k) p.corners[k].q_ideal_px = corners[k];
  return p;
}

// Whether q lies in the quadrilateral of the polygon's corners' ideal pixels, its boundary included
// (within 1e-9 px): inside by the crossing number, or on an edge.
bool quadrilateral_holds(const SurfacePolygon& polygon, const Vec2& q) {
  bool inside = false;
  for (std::size_t k = 0; k < 4; ++k) {
    const Vec2 a = polygon.corners[k].q_ideal_px, b = polygon.corners[(k + 1) % 4].q_ideal_px;
    const Vec2 ab = b - a, aq = q - a;
    const double along = ab.dot(aq) / ab.squaredNorm();
    if (along >= 0.0 && along <= 1.0 && std::abs(ab.x() * aq.y() - ab.y() * aq.x()) <= 1e-9 * ab.norm()) return true;
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < a.x() + (q.y() - a.y()) * ab.x() / ab.y()) inside = !inside;
  }
  return inside;
}

}  // namespace

TEST_CASE("a wall filling a small camera's view, sampled every 0.1 rad, by hand", "[ALG-approximated-points][ERR-4.22][analytic]") {
  // f = 100 px, 64 × 48: tan θ ∈ [−0.32, 0.32) gives θ = −0.3 … 0.3 (7 columns); tan φ/cos θ ∈ [−0.24, 0.24)
  // gives φ = −0.2 … 0.2 (5 rows, even at θ = 0.3): 35 directions, all on the wall 10 m ahead.
  const Camera camera = test::pinhole_camera(64, 48, 100.0);
  SamplingParameters parameters;
  parameters.step_rad = 0.1;
  const auto T_o_from_c = Transform<frame::o, frame::c>::from_rotation_translation(Mat3::Identity(), Vec3(1, 2, 3), "T");
  const ApproximatedPoints a = approximated_points({wall(10, -100, -100, 200, 200)}, camera, T_o_from_c, parameters);
  CHECK(a.directions == 35);
  REQUIRE(a.points.size() == 35);
  CHECK(a.no_polygon == 0);
  const ApproximatedPoint& first = a.points.front();  // j = −2, i = −3
  CHECK(max_abs_difference(first.p_c, 10.0 * grid_direction_c(-0.3, -0.2) / (std::cos(0.3) * std::cos(0.2))) < 1e-12);
  CHECK(first.range_m == fovx::test::near_exact(10.0 / (std::cos(0.3) * std::cos(0.2))));
  CHECK(max_abs_difference(first.p_o, first.p_c + Vec3(1, 2, 3)) < 1e-12);
  CHECK(a.points[1].p_c.x() > first.p_c.x());  // θ runs fastest
  // A nearer wall in front of it wins; no polygon leaves all out.
  const ApproximatedPoints nearer =
      approximated_points({wall(10, -100, -100, 200, 200), wall(5, -100, -100, 200, 200)}, camera, T_o_from_c, parameters);
  CHECK(nearer.points.front().polygon == 1);
  CHECK(nearer.points.front().p_c.z() == fovx::test::near_exact(5.0));
  CHECK(approximated_points({}, camera, T_o_from_c, parameters).no_polygon == 35);
  // The camera has no range limit (Table 4.2, ERR-4.22): a wall 40 m ahead gives all its points; with the
  // laser's 30 m as Z_max,F, none.
  const ApproximatedPoints far = approximated_points({wall(40, -100, -100, 200, 200)}, camera, T_o_from_c, parameters);
  CHECK(far.points.size() == 35);
  CHECK(far.far == 0);
  SamplingParameters laser_reach = parameters;
  laser_reach.polygon.max_range_m = 30.0;
  const ApproximatedPoints cut = approximated_points({wall(40, -100, -100, 200, 200)}, camera, T_o_from_c, laser_reach);
  CHECK(cut.points.empty());
  CHECK(cut.far == 35);
  // A floor 1.5 m below, every 0.02 rad: 31 columns (|θ| ≤ 0.30). The row φ = 0.02 meets it at less than
  // 2° (sin 0.02 < sin 2°), the row φ = 0.04 at 1.5/sin 0.04 = 37.5 m (> 30 m), the row φ = 0.06 at 25 m.
  SurfacePolygon floor = wall(10, -100, -100, 200, 200);
  floor.plane = Plane{Vec3(0, 1.5, 10), Vec3::UnitZ(), Vec3::UnitX(), Vec3(0, -1, 0)};
  SamplingParameters fine;
  fine.step_rad = 0.02;
  const ApproximatedPoints on_floor = approximated_points({floor}, camera, T_o_from_c, fine);
  CHECK(on_floor.grazing == 31);
  CHECK(on_floor.far == 0);
  REQUIRE_FALSE(on_floor.points.empty());
  CHECK(on_floor.points.front().range_m == Approx(1.5 / std::sin(0.04)).epsilon(1e-12));  // θ = −0.30, φ = 0.04
  fine.polygon.max_range_m = 30.0;
  const ApproximatedPoints on_floor_30 = approximated_points({floor}, camera, T_o_from_c, fine);
  CHECK(on_floor_30.far == 31);
  REQUIRE_FALSE(on_floor_30.points.empty());
  CHECK(on_floor_30.points.front().range_m == Approx(1.5 / std::sin(0.06)).epsilon(1e-12));  // θ = −0.30, φ = 0.06
  parameters.step_rad = -0.1;
  CHECK_THROWS_WITH(approximated_points({}, camera, T_o_from_c, parameters), Catch::Contains("step_rad"));
  // A tiny step reached a cast to int beyond its range (undefined) and asked for ~10^600 rays.
  parameters.step_rad = 1e-300;
  CHECK_THROWS_WITH(approximated_points({}, camera, T_o_from_c, parameters), Catch::Contains("too fine"));
}

TEST_CASE("the grid reaches one step past the farthest image border, and 40 001 directions a side is the limit",
          "[ALG-approximated-points][analytic]") {
  // 64 × 48 at f = 100 px, c = (31.5, 23.5): the pixel areas span [−0.5, 63.5), so the farthest border is
  // 32.0 px to either side (not width − c_x = 32.5), atan(0.32) = 0.3097 rad, so Δ_s = 0.01 gives
  // ⌈30.97⌉ + 1 = 32, and Δ_s = 0 means 1/f_x = 0.01.
  const Camera camera = test::pinhole_camera(64, 48, 100.0);
  CHECK(grid_index_bound(camera, 0.01) == 32);
  CHECK(grid_index_bound(camera, 0.0) == 32);
  Camera wide = camera;
  wide.fy_px = 50.0;  // the smaller focal length decides: atan(0.64) = 0.5693 rad
  CHECK(grid_index_bound(wide, 0.01) == 58);
  const double angle_rad = std::atan(0.32);
  CHECK(grid_index_bound(camera, angle_rad / 19998.5) == 20000);
  CHECK(test::rejected_argument([&] { grid_index_bound(camera, angle_rad / 19999.5); }) == "parameters.step_rad");
  CHECK(test::rejected_argument([&] { grid_index_bound(camera, -0.01); }) == "parameters.step_rad");
  CHECK(test::rejected_argument([&] { grid_index_bound(camera, NAN); }) == "parameters.step_rad");
}

TEST_CASE("no direction at the grid's bound projects into the image, so the grid misses none", "[ALG-approximated-points][property]") {
  rc::prop("cameras without skew, principal points anywhere in the image, steps of 0.005 to 0.05 rad", [] {
    Camera camera = test::pinhole_camera(*rc::gen::inRange(1, 700), *rc::gen::inRange(1, 500), *test::uniform(20, 2000));
    camera.fy_px = camera.fx_px * *test::uniform(0.5, 2.0);
    camera.cx_px = *test::uniform(-0.5, camera.width_px - 0.5);
    camera.cy_px = *test::uniform(-0.5, camera.height_px - 0.5);
    const double step_rad = *test::uniform(0.005, 0.05);
    const int bound = grid_index_bound(camera, step_rad);
    const Mat3 K = camera.camera_matrix();
    const auto projects_inside = [&](int i, int j) {
      const Vec3 d = grid_direction_c(i * step_rad, j * step_rad);
      if (!(d.z() > 0.0)) return false;
      const Vec3 q = K * d;
      const double u = q.x() / q.z(), v = q.y() / q.z();
      return u >= -0.5 && u < camera.width_px - 0.5 && v >= -0.5 && v < camera.height_px - 0.5;
    };
    for (int k = -bound; k <= bound; ++k) {
      RC_ASSERT_FALSE(projects_inside(bound, k) || projects_inside(-bound, k));
      RC_ASSERT_FALSE(projects_inside(k, bound) || projects_inside(k, -bound));
    }
  });
}

TEST_CASE("every approximated point lies on its polygon's plane, inside its quadrilateral, and no polygon is nearer",
          "[ALG-approximated-points][property]") {
  rc::prop("random walls in front of a small camera", [] {
    const Camera camera = test::pinhole_camera(64, 48, 100.0);
    std::vector<SurfacePolygon> polygons;
    for (int k = *rc::gen::inRange(1, 4); k > 0; --k) {
      const double u0 = *test::uniform(-10, 50), v0 = *test::uniform(-10, 40);
      const double w = *test::uniform(6, 40), h = *test::uniform(6, 30);  // a few grid steps at least
      SurfacePolygon p = wall(*test::uniform(2, 25), u0, v0, u0 + w, v0 + h);
      // Corners moved by up to a fifth of the sides: a general quadrilateral, not its pixel box.
      for (PolygonCorner& c : p.corners) c.q_ideal_px += Vec2(*test::uniform(-0.2, 0.2) * w, *test::uniform(-0.2, 0.2) * h);
      // Tilted by up to 55°, facing the camera (walls seen edge-on are the grazing case, tested by hand).
      p.plane.normal = -Vec3(*test::uniform(-1, 1), *test::uniform(-1, 1), 1.0).normalized();
      polygons.push_back(p);
    }
    SamplingParameters parameters;
    parameters.step_rad = *test::uniform(0.005, 0.05);
    const ApproximatedPoints a = approximated_points(polygons, camera, Transform<frame::o, frame::c>(), parameters);
    RC_ASSERT(static_cast<long long>(a.points.size()) + a.no_polygon + a.grazing + a.far == a.directions);
    RC_CLASSIFY(polygons.size() > 1, "several polygons");
    RC_CLASSIFY(a.grazing > 0, "some direction grazing");
    RC_CLASSIFY(a.points.empty(), "no point");
    for (const ApproximatedPoint& p : a.points) {
      const SurfacePolygon& polygon = polygons[static_cast<std::size_t>(p.polygon)];
      RC_ASSERT(std::abs(polygon.plane.normal.dot(p.p_c - polygon.plane.centroid)) < 1e-9);
      RC_ASSERT(std::abs(p.range_m - p.p_c.norm()) < 1e-12);
      const Vec3 d = p.p_c.normalized();
      const Vec3 projected = camera.camera_matrix() * d;
      const Vec2 q(projected.x() / projected.z(), projected.y() / projected.z());
      // Checked without the sampling's own helper (polygon_range_m): q inside the corners' quadrilateral,
      // and no other polygon whose quadrilateral holds q meets the ray nearer in front of the camera.
      RC_ASSERT(quadrilateral_holds(polygon, q));
      for (const SurfacePolygon& other : polygons) {
        const double t = other.plane.normal.dot(other.plane.centroid) / other.plane.normal.dot(d);
        if (quadrilateral_holds(other, q) && t > 0.0) RC_ASSERT(t >= p.range_m - 1e-9);
      }
    }
  });
}

TEST_CASE("polygons and parameters that would give non-finite points are rejected by name", "[ALG-approximated-points][analytic]") {
  using fovx::test::rejected_argument;
  const Camera camera = test::pinhole_camera(64, 48, 100.0);
  const auto T_o_from_c = Transform<frame::o, frame::c>::from_rotation_translation(Mat3::Identity(), Vec3::Zero(), "T");
  const auto sampled = [&](const std::vector<SurfacePolygon>& polygons, const SamplingParameters& parameters) {
    return rejected_argument([&] { approximated_points(polygons, camera, T_o_from_c, parameters); });
  };
  SamplingParameters parameters;
  parameters.step_rad = 0.1;
  SurfacePolygon nan_corner = wall(10, -100, -100, 200, 200);
  nan_corner.corners[2].q_ideal_px.x() = NAN;
  SurfacePolygon nan_normal = wall(10, -100, -100, 200, 200);
  nan_normal.plane.normal.z() = NAN;
  CHECK(sampled({wall(10, -100, -100, 200, 200), nan_corner}, parameters) == "polygons[1].corners.q_ideal_px");
  CHECK(sampled({nan_normal}, parameters) == "polygons[0].plane.normal");
  SamplingParameters far_nan = parameters;
  far_nan.polygon.max_range_m = NAN;
  CHECK(sampled({wall(10, -100, -100, 200, 200)}, far_nan) == "parameters.polygon.max_range_m");
}
