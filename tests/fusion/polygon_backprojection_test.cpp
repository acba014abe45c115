// spec: ALG-polygon-backprojection
// A trapezoid's corners from the edge image onto the segment's plane, the polygon Ê_O (§4.4.3).
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>

#include "fovx/fusion/polygon_backprojection.hpp"
#include "fovx/sensors/camera_model.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"
#include "support/tolerances.hpp"

using namespace fovx;
using fovx::test::max_abs_difference;

namespace {

Camera full_camera(const OpenCvDistortion& distortion = {}) {
  Camera c;
  c.fx_px = c.fy_px = 500.0;
  c.cx_px = 320.0;
  c.cy_px = 240.0;
  c.distortion = distortion;
  return c;
}

Plane wall_at(double z_m) { return Plane{Vec3(0, 0, z_m), Vec3::UnitX(), -Vec3::UnitY(), Vec3(0, 0, -1)}; }

}  // namespace

TEST_CASE("corners of a wall 10 m ahead, behind it, grazing and far, by hand", "[ALG-polygon-backprojection][ERR-4.22][analytic]") {
  const Camera camera = full_camera();
  const PolygonParameters parameters;
  // Edge pixel (160, 120) sits on the full-resolution (320, 240), the principal point: straight ahead.
  const PolygonCorner centre = backprojected_corner(camera, wall_at(10), Vec2(160, 120), parameters);
  CHECK(centre.status == CornerStatus::valid);
  CHECK(max_abs_difference(centre.p_c, Vec3(0, 0, 10)) < 1e-12);
  // (260, 120) → (520, 240): x = 200/500 · 10 = 4 m.
  CHECK(max_abs_difference(backprojected_corner(camera, wall_at(10), Vec2(260, 120), parameters).p_c, Vec3(4, 0, 10)) < 1e-12);
  CHECK(backprojected_corner(camera, wall_at(-10), Vec2(160, 120), parameters).status == CornerStatus::behind);
  // The camera has no range limit by default (Table 4.2, ERR-4.22); the laser's 30 m makes 40 m far.
  CHECK(backprojected_corner(camera, wall_at(40), Vec2(160, 120), parameters).status == CornerStatus::valid);
  CHECK(backprojected_corner(camera, wall_at(40), Vec2(160, 120), PolygonParameters{parameters.grazing_angle_rad, 30.0}).status ==
        CornerStatus::far);
  // The edge pixel by its own name, not as the pyramid helper's q_level_px.
  CHECK(test::rejected_argument([&] { backprojected_corner(camera, wall_at(10), Vec2(NAN, 120), parameters); }) == "q_edge_px");
  // And one that overflows when doubled to full resolution (before: the undistortion's q_observed_px).
  CHECK(test::rejected_argument([&] { backprojected_corner(camera, wall_at(10), Vec2(1.5e308, 120), parameters); }) == "q_edge_px");
  // The ground 1.5 m below the camera (normal −y_c) seen 1° below the axis: grazing; 10° below: valid.
  const Plane ground{Vec3(0, 1.5, 10), Vec3::UnitZ(), Vec3::UnitX(), Vec3(0, -1, 0)};
  const double one_degree_px = 500.0 * std::tan(test::kPi / 180) / 2, ten_degrees_px = 500.0 * std::tan(test::kPi / 18) / 2;
  CHECK(backprojected_corner(camera, ground, Vec2(160, 120 + one_degree_px), parameters).status == CornerStatus::grazing);
  const PolygonCorner below = backprojected_corner(camera, ground, Vec2(160, 120 + ten_degrees_px), parameters);
  CHECK(below.status == CornerStatus::valid);
  CHECK(below.p_c.z() == Approx(1.5 / std::tan(test::kPi / 18)).epsilon(1e-12));
  // Membership: inside the corners' ideal quadrilateral and in front of the plane.
  SurfacePolygon square{wall_at(10), {}};
  const Vec2 corners[4] = {{220, 140}, {420, 140}, {420, 340}, {220, 340}};
  for (int k = 0; k < 4; ++k)
    square.corners[static_cast<std::size_t>(k)] = PolygonCorner{corners[k], Vec3::UnitZ(), Vec3::Zero(), CornerStatus::valid};
  const auto ray = [&](const Vec2& q) { return ray_c_from_pixel(camera.camera_matrix(), q); };
  CHECK(polygon_range_m(square, Vec2(320, 240), ray(Vec2(320, 240))).value() == fovx::test::near_exact(10.0));
  CHECK(polygon_range_m(square, Vec2(420, 240), ray(Vec2(420, 240))).value() == fovx::test::near_exact(std::hypot(10.0, 2.0)));
  CHECK_FALSE(polygon_range_m(square, Vec2(421, 240), ray(Vec2(421, 240))));
}

TEST_CASE("a corner on its plane reprojects onto the trapezoid's corner", "[ALG-polygon-backprojection][property]") {
  rc::prop("random planes in front of a distorting camera", [] {
    const Camera camera = full_camera(OpenCvDistortion{-0.08, 0.02, 0.001, -0.001, 0.0});
    const Mat3 R = *test::any_rotation();
    const Vec3 centroid = *test::vec3_in(-3, 3) + Vec3(0, 0, 12);
    Plane plane{centroid, R.col(0), R.col(1), R.col(0).cross(R.col(1))};
    if (plane.normal.dot(centroid) > 0) plane.normal = -plane.normal;
    const Vec2 q_edge(*test::uniform(0, 319), *test::uniform(0, 239));
    const PolygonCorner corner = backprojected_corner(camera, plane, q_edge, PolygonParameters{0.0, 1e9});
    // A corner that is not valid must be so by the spec's reasons, computed here from its ray: it meets
    // the plane at t = (n·m)/(n·d) ≤ 0 (behind), or beyond 10⁹ m (far). Otherwise it lies on the plane.
    const double t = plane.normal.dot(plane.centroid) / plane.normal.dot(corner.ray_c);
    RC_CLASSIFY(corner.status == CornerStatus::valid, "valid");
    if (corner.status == CornerStatus::behind) {
      RC_ASSERT(!(t > 0.0));
      return;
    }
    RC_ASSERT(corner.status != CornerStatus::grazing);  // θ_graze = 0: no ray meets a plane at less
    RC_ASSERT(t > 0.0);
    RC_ASSERT((corner.status == CornerStatus::far) == (t * corner.ray_c.norm() > 1e9));
    if (corner.status == CornerStatus::far) return;
    RC_ASSERT(std::abs(plane.normal.dot(corner.p_c - plane.centroid)) < 1e-8);
    const ImageProjection back = project_camera_frame_point(camera_at_pyramid_level(camera, 1), corner.p_c);
    RC_ASSERT(max_abs_difference(back.q_px, q_edge) < 1e-6);
  });
}

TEST_CASE("a plane or parameters that would make a corner non-finite are rejected by name", "[ALG-polygon-backprojection][analytic]") {
  using fovx::test::rejected_argument;
  const Camera camera = full_camera();
  const auto corner = [&](const Plane& plane, const PolygonParameters& parameters) {
    return rejected_argument([&] { backprojected_corner(camera, plane, Vec2(160, 120), parameters); });
  };
  Plane nan_centroid = wall_at(10);
  nan_centroid.centroid.y() = NAN;
  Plane long_normal = wall_at(10);
  long_normal.normal *= 2.0;
  Plane nan_normal = wall_at(10);
  nan_normal.normal.x() = NAN;
  CHECK(corner(nan_centroid, {}) == "plane.centroid");
  CHECK(corner(long_normal, {}) == "plane.normal");
  CHECK(corner(nan_normal, {}) == "plane.normal");
  CHECK(corner(wall_at(10), PolygonParameters{NAN, 30.0}) == "parameters.grazing_angle_rad");
  CHECK(corner(wall_at(10), PolygonParameters{-0.1, 30.0}) == "parameters.grazing_angle_rad");
  CHECK(corner(wall_at(10), PolygonParameters{2.0, 30.0}) == "parameters.grazing_angle_rad");
  CHECK(corner(wall_at(10), PolygonParameters{0.03, NAN}) == "parameters.max_range_m");
  CHECK(corner(wall_at(10), PolygonParameters{0.03, -INFINITY}) == "parameters.max_range_m");
  CHECK(corner(wall_at(10), PolygonParameters{0.03, 0.0}) == "parameters.max_range_m");
  // The ends of θ_graze's interval are admissible.
  CHECK(backprojected_corner(camera, wall_at(10), Vec2(160, 120), PolygonParameters{0.0, 30.0}).status == CornerStatus::valid);
  CHECK(backprojected_corner(camera, wall_at(10), Vec2(160, 120), PolygonParameters{test::kPi / 2, 30.0}).status == CornerStatus::valid);
}
