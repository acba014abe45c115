// spec: ALG-laser-distance, EQ-4.11
// How far an approximated point lies from its segment's laser points, on a wall facing the camera whose
// lengths follow from the pinhole by hand, and under random walls and legs.
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>

#include "fovx/fusion/laser_distance.hpp"
#include "fovx/fusion/significance.hpp"
#include "support/cameras.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;

namespace {

constexpr double kF = 500.0;

// Legs along the edge image's rows v_upper and v_lower (edge-image pixels, columns as search axis).
LaserTrapezoid horizontal_legs(double v_upper, double v_lower) {
  return LaserTrapezoid{100.0, 220.0, Line2{Vec2(100.0, v_upper), Vec2::UnitX()}, Line2{Vec2(100.0, v_lower), Vec2::UnitX()}};
}

Plane wall_at(double z_m) {
  Plane p;
  p.centroid = Vec3(0, 0, z_m);
  p.normal = Vec3(0, 0, -1);
  return p;
}

SnapshotView view() { return SnapshotView{test::pinhole_camera(640, 480, kF), SearchAxis::columns, PolygonParameters{}}; }

// The point of the wall z = 10 seen at the edge-image pixel (u, v): full resolution (2u, 2v), then the pinhole.
Vec3 on_wall(double u_edge, double v_edge) { return Vec3((2 * u_edge - 319.5) / kF * 10.0, (2 * v_edge - 239.5) / kF * 10.0, 10.0); }

}  // namespace

TEST_CASE("on a wall facing the camera the lengths are the rows' spacing scaled by Z/f", "[ALG-laser-distance][analytic]") {
  // Legs at edge rows 100 and 140: full rows 200 and 280, y = (200 − 239.5)/50 = −0.79 and 0.81 m on the
  // wall at 10 m, so |kl| = 1.6 m. A point at edge row 180 (y = 2.41 m) lies 3.2 m from the upper leg.
  const auto below = laser_distance_on_plane(horizontal_legs(100, 140), wall_at(10), on_wall(160, 180), view());
  REQUIRE(below);
  CHECK(below->kl_m == Approx(1.6).epsilon(1e-12));
  CHECK(below->kp_m == Approx(3.2).epsilon(1e-12));
  CHECK(below->k_c.y() == Approx(-0.79).epsilon(1e-12));
  CHECK(eta_by_distance(0.1, below->kl_m, below->kp_m) == Approx(0.05).epsilon(1e-12));
  // Between the legs (edge row 120, y = 0.01 m): the farther leg is the lower one, 0.8 m away.
  const auto inside = laser_distance_on_plane(horizontal_legs(100, 140), wall_at(10), on_wall(160, 120), view());
  REQUIRE(inside);
  CHECK(inside->kp_m == Approx(0.8).epsilon(1e-12));
  CHECK(inside->k_c.y() == Approx(0.81).epsilon(1e-12));
  CHECK(eta_by_distance(0.1, inside->kl_m, inside->kp_m) == 0.1);
}

TEST_CASE("a point behind the camera or legs that meet the plane behind it give no distance", "[ALG-laser-distance][analytic]") {
  CHECK_FALSE(laser_distance_on_plane(horizontal_legs(100, 140), wall_at(10), Vec3(0, 0, -10), view()));
  // A floor 1 m below the camera (y = 1 down): rows above the horizon (edge row 119.75) never meet it.
  Plane floor;
  floor.centroid = Vec3(0, 1, 10);
  floor.normal = Vec3(0, -1, 0);
  const Vec3 p(0.0, 1.0, 10.0);  // edge row 119.75 + 250/10 = 144.75
  CHECK_FALSE(laser_distance_on_plane(horizontal_legs(60, 150), floor, p, view()));
  CHECK(laser_distance_on_plane(horizontal_legs(130, 150), floor, p, view()));
}

TEST_CASE("a trapezoid, plane or point that would give non-finite lengths is rejected by name", "[ALG-laser-distance][analytic]") {
  using fovx::test::rejected_argument;
  LaserTrapezoid nan_end = horizontal_legs(100, 140);
  nan_end.u_max = NAN;
  Plane tilted = wall_at(10);
  tilted.normal = Vec3(0, 1, -1);
  CHECK(rejected_argument([&] { laser_distance_on_plane(nan_end, wall_at(10), on_wall(160, 180), view()); }) == "trapezoid.u_max");
  LaserTrapezoid nan_leg = horizontal_legs(100, 140);
  nan_leg.lower.direction.y() = NAN;
  CHECK(rejected_argument([&] { laser_distance_on_plane(nan_leg, wall_at(10), on_wall(160, 180), view()); }) ==
        "trapezoid.lower.direction");
  CHECK(rejected_argument([&] { laser_distance_on_plane(horizontal_legs(100, 140), tilted, on_wall(160, 180), view()); }) ==
        "plane_c.normal");
  CHECK(rejected_argument([&] { laser_distance_on_plane(horizontal_legs(100, 140), wall_at(10), Vec3(0, NAN, 10), view()); }) == "p_c");
}

TEST_CASE("k and l lie on the plane, and η_d falls as the point leaves the trapezoid", "[ALG-laser-distance][EQ-4.11][property]") {
  rc::prop("random tilted walls, legs and points along one column", [] {
    const double depth = *test::uniform(3, 25), tilt = *test::uniform(-0.6, 0.6);
    Plane plane;
    plane.centroid = Vec3(0, 0, depth);
    plane.normal = Vec3(std::sin(tilt), 0, -std::cos(tilt));
    const double v_upper = *test::uniform(20, 110), v_lower = v_upper + *test::uniform(1, 60);
    const double slope = *test::uniform(-0.3, 0.3), u = *test::uniform(100, 220);
    const LaserTrapezoid t{100.0, 220.0, Line2{Vec2(100.0, v_upper), Vec2(1, slope).normalized()},
                           Line2{Vec2(100.0, v_lower), Vec2(1, slope).normalized()}};
    const Camera camera = test::pinhole_camera(640, 480, kF);
    const auto on_plane = [&](double v_edge) {
      const Vec3 d((2 * u - camera.cx_px) / kF, (2 * v_edge - camera.cy_px) / kF, 1.0);
      return Vec3(d * (plane.normal.dot(plane.centroid) / plane.normal.dot(d)));
    };
    const double v_lower_here = v_lower + slope * (u - 100.0);
    double previous_eta = 1.0;
    for (double beyond = 0.0; beyond < 60.0; beyond += 7.5) {
      const auto d = laser_distance_on_plane(t, plane, on_plane(v_lower_here + beyond), SnapshotView{camera, SearchAxis::columns, {}});
      RC_ASSERT(d.has_value());
      RC_ASSERT(std::abs(plane.normal.dot(d->k_c - plane.centroid)) < 1e-9 * depth);
      RC_ASSERT(std::abs(plane.normal.dot(d->l_c - plane.centroid)) < 1e-9 * depth);
      const double eta = eta_by_distance(1.0, d->kl_m, d->kp_m);
      RC_ASSERT(eta <= previous_eta + 1e-12);
      RC_ASSERT((beyond == 0.0) == (eta >= 1.0 - 1e-9));
      previous_eta = eta;
    }
  });
}

TEST_CASE("with rows as the search axis the legs are read along the image rows", "[ALG-laser-distance][property]") {
  rc::prop("the transposed setting gives the transposed lengths on a wall facing the camera", [] {
    const double a = *test::uniform(20, 100), b = a + *test::uniform(1, 40), w = *test::uniform(10, 230);
    const Camera square = test::pinhole_camera(480, 480, kF);
    const Vec3 p_columns((2 * 120.0 - 239.5) / kF * 10.0, (2 * w - 239.5) / kF * 10.0, 10.0);
    const Vec3 p_rows(p_columns.y(), p_columns.x(), 10.0);
    const LaserTrapezoid t{0.0, 1.0, Line2{Vec2(0.0, a), Vec2::UnitX()}, Line2{Vec2(0.0, b), Vec2::UnitX()}};
    const auto by_columns = laser_distance_on_plane(t, wall_at(10), p_columns, SnapshotView{square, SearchAxis::columns, {}});
    const auto by_rows = laser_distance_on_plane(t, wall_at(10), p_rows, SnapshotView{square, SearchAxis::rows, {}});
    RC_ASSERT(by_columns && by_rows);
    RC_ASSERT(std::abs(by_columns->kl_m - by_rows->kl_m) < 1e-9);
    RC_ASSERT(std::abs(by_columns->kp_m - by_rows->kp_m) < 1e-9);
  });
}

TEST_CASE("beside the trapezoid the nearest base stands in for the legs", "[ALG-laser-distance][ERR-4.18][analytic]") {
  // Legs at rows 100 and 140 between the bases u = 100 and u = 220. The point at edge pixel (250, 130)
  // lies beside them: k' and l' are the base's corners (220, 100) and (220, 140), on the wall at
  // x = 2.41 m, y = −0.79 and 0.81 m; p̃ = (3.61, 0.41): 1.2√2 m from the upper corner (the farther one).
  const auto d = laser_distance_on_plane(horizontal_legs(100, 140), wall_at(10), on_wall(250, 130), view());
  REQUIRE(d);
  CHECK(d->k_c.x() == Approx(2.41).epsilon(1e-12));
  CHECK(d->k_c.y() == Approx(-0.79).epsilon(1e-12));
  CHECK(d->kl_m == Approx(1.6).epsilon(1e-12));
  CHECK(d->kp_m == Approx(1.2 * std::sqrt(2.0)).epsilon(1e-12));
}

TEST_CASE("beside the trapezoid η_d falls as the point moves away from the base", "[ALG-laser-distance][EQ-4.11][ERR-4.18][property]") {
  rc::prop("a wall facing the camera, points at a fixed row ever farther beside the bases", [] {
    const double v_upper = *test::uniform(20, 110), v_lower = v_upper + *test::uniform(1, 60);
    const double row = *test::uniform(v_upper, v_lower);
    const bool right = *rc::gen::arbitrary<bool>();
    double previous = 1.0;
    for (double beside = 0.0; beside <= 90.0; beside += 10.0) {
      const double u = right ? 220.0 + beside : 100.0 - beside;
      const auto d = laser_distance_on_plane(horizontal_legs(v_upper, v_lower), wall_at(10), on_wall(u, row), view());
      RC_ASSERT(d.has_value());
      const double eta = eta_by_distance(1.0, d->kl_m, d->kp_m);
      RC_ASSERT(eta <= previous + 1e-12);
      previous = eta;
    }
    RC_ASSERT(previous < 1.0);
  });
}

TEST_CASE("bases in the wrong order and legs through far pixels are named by the trapezoid's members", "[ALG-laser-distance][bad-input]") {
  using fovx::test::rejected_argument;
  // u_max below u_min made std::clamp's bounds cross (undefined behaviour).
  LaserTrapezoid crossed = horizontal_legs(100, 140);
  crossed.u_max = crossed.u_min - 1.0;
  CHECK(rejected_argument([&] { laser_distance_on_plane(crossed, wall_at(10), on_wall(160, 180), view()); }) == "trapezoid.u_max");
  // A leg's pixel 10³⁰⁰ px away: its undistortion or back-projection fails under the leg's point.
  LaserTrapezoid far = horizontal_legs(100, 140);
  far.upper.point = Vec2(100.0, 1e300);
  SnapshotView distorted = view();
  distorted.camera.distortion = OpenCvDistortion{-0.08, 0.02, 0.0, 0.0, 0.0};
  CHECK(rejected_argument([&] { laser_distance_on_plane(far, wall_at(10), on_wall(160, 180), distorted); }) == "trapezoid.upper.point");
}
