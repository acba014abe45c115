// The scene's ray casts against hand-derived intersections, and the first hit as the nearest of all.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "fovx/sim/scene.hpp"
#include "support/geometry_generators.hpp"
#include "support/tolerances.hpp"

namespace {

using namespace fovx;
using namespace fovx::sim;
using fovx::test::uniform;
using fovx::test::vec3_in;

Scene scene_with_materials() {
  Scene scene;
  for (int i = 0; i < 4; ++i) scene.materials.push_back(Material{std::to_string(i), 0.5, 0.5, {}, {}, 0});
  return scene;
}

Ray ray_towards(const Vec3& from, const Vec3& to) { return Ray{from, (to - from).normalized()}; }

}  // namespace

TEST_CASE("a ray meets the ground at h / cos of its angle from the vertical", "[sim][analytic]") {
  Scene scene = scene_with_materials();
  scene.grounds.push_back(GroundPlane{0.0, 1, {}});
  const double h = 6.0, angle = 70.0 * test::kPi / 180.0;
  const Ray ray{Vec3(0, 0, -h), Vec3(std::sin(angle), 0, std::cos(angle))};
  const auto hit = first_hit(scene, ray, 100.0);
  REQUIRE(hit);
  CHECK(hit->range_m == fovx::test::near_exact(h / std::cos(angle)));
  CHECK(hit->material == 1);
  CHECK(hit->normal_o.isApprox(Vec3(0, 0, -1)));
  CHECK_FALSE(first_hit(scene, ray, 0.99 * h / std::cos(angle)));
  CHECK_FALSE(first_hit(scene, Ray{Vec3(0, 0, -h), Vec3(0, 0, -1)}, 100.0));
}

TEST_CASE("boxes, cylinders and patches by hand", "[sim][analytic]") {
  Scene scene = scene_with_materials();
  SECTION("an axis-aligned box is entered through its near face") {
    scene.boxes.push_back(Box{Vec3(10, 0, 0), Vec3(1, 2, 3), 0.0, 2});
    const auto hit = first_hit(scene, Ray{Vec3::Zero(), Vec3::UnitX()}, 100.0);
    REQUIRE(hit);
    CHECK(hit->range_m == fovx::test::near_exact(9.0));
    CHECK(hit->normal_o.isApprox(Vec3(-1, 0, 0)));
  }
  SECTION("a box turned by 90° swaps its sides") {
    scene.boxes.push_back(Box{Vec3(10, 0, 0), Vec3(1, 2, 3), test::kPi / 2, 2});
    const auto hit = first_hit(scene, Ray{Vec3::Zero(), Vec3::UnitX()}, 100.0);
    REQUIRE(hit);
    CHECK(hit->range_m == fovx::test::near_exact(8.0));
  }
  SECTION("a vertical cylinder is met at its radius, above its top it is missed, from above on its cap") {
    scene.cylinders.push_back(VerticalCylinder{Vec3(5, 0, 0), 0.5, 2.0, 3});
    const auto side = first_hit(scene, Ray{Vec3(0, 0, -1), Vec3::UnitX()}, 100.0);
    REQUIRE(side);
    CHECK(side->range_m == fovx::test::near_exact(4.5));
    CHECK(side->normal_o.isApprox(Vec3(-1, 0, 0)));
    CHECK_FALSE(first_hit(scene, Ray{Vec3(0, 0, -2.5), Vec3::UnitX()}, 100.0));
    const auto cap = first_hit(scene, Ray{Vec3(5, 0.2, -10), Vec3::UnitZ()}, 100.0);
    REQUIRE(cap);
    CHECK(cap->range_m == fovx::test::near_exact(8.0));
  }
  SECTION("a patch is seen from both sides inside its half extents only") {
    scene.patches.push_back(Patch{Vec3(3, 0, 0), Vec3(0, 0.5, 0), Vec3(0, 0, 0.25), 1, false});
    CHECK(first_hit(scene, Ray{Vec3::Zero(), Vec3::UnitX()}, 10.0)->range_m == fovx::test::near_exact(3.0));
    CHECK(first_hit(scene, Ray{Vec3(6, 0, 0), -Vec3::UnitX()}, 10.0)->range_m == fovx::test::near_exact(3.0));
    CHECK_FALSE(first_hit(scene, ray_towards(Vec3::Zero(), Vec3(3, 0.51, 0)), 10.0));
    CHECK_FALSE(first_hit(scene, ray_towards(Vec3::Zero(), Vec3(3, 0, 0.26)), 10.0));
  }
}

TEST_CASE("the calibration target's regions: border, strips on the legs, checkerboard, black", "[sim][analytic]") {
  Scene scene = scene_with_materials();
  TriangleTarget t;  // in o = t: the plane z = 0, seen from z < 0 looking along +z
  t.base_m = 0.8;
  t.height_m = 0.8;
  t.border_m = 0.05;
  t.strip_width_m = 0.002;
  t.checker_rows = t.checker_cols = 2;
  t.checker_square_m = 0.1;
  t.checker_center_y_m = 0.2;
  t.black = 0;
  t.white = 1;
  t.reflector = 2;
  scene.targets.push_back(t);
  const auto material_at = [&](double x, double y) {
    const auto hit = first_hit(scene, Ray{Vec3(x, y, -1), Vec3::UnitZ()}, 10.0);
    return hit ? hit->material : -1;
  };
  // The left leg runs from (-0.4, 0) to (0, 0.8); at y = 0.4 it is at x = -0.2, its inward normal is
  // (0.8, -0.4)/|…| = (0.894, -0.447), so 1 mm inside is x = -0.2 + 0.001/0.894.
  CHECK(material_at(-0.2 + 0.001 / 0.894427, 0.4) == 2);
  CHECK(material_at(0.2 - 0.001 / 0.894427, 0.4) == 2);
  CHECK(material_at(-0.2 + 0.003 / 0.894427, 0.4) == 0);
  CHECK(material_at(-0.2 - 0.02 / 0.894427, 0.4) == 1);
  CHECK(material_at(-0.2 - 0.06 / 0.894427, 0.4) == -1);
  CHECK(material_at(0.0, -0.03) == 1);
  CHECK(material_at(0.0, -0.06) == -1);
  CHECK(material_at(-0.05, 0.15) == 1);  // checker square (0, 0): light
  CHECK(material_at(0.05, 0.15) == 0);   // its neighbour: dark
  CHECK(material_at(0.0, 0.6) == 0);
}

TEST_CASE("a fence has a post every spacing and its bars within its bounds", "[sim][analytic]") {
  FenceLayout f;
  f.start_o_m = Vec3(0, -5, 0);
  f.end_o_m = Vec3(0, 5, 0);
  f.post_spacing_m = 2.5;
  f.bar_count = 3;
  const BoxGroup g = fence_boxes(f);
  CHECK(g.boxes.size() == 5 + 3);
  for (const Box& b : g.boxes) {
    CHECK((b.center_o_m.array() >= g.bound_min_o_m.array()).all());
    CHECK((b.center_o_m.array() <= g.bound_max_o_m.array()).all());
    CHECK(b.center_o_m.z() < 0.0);  // above the ground
  }
}

TEST_CASE("a ray starting inside a fence's bounds still meets its posts", "[sim][analytic]") {
  Scene scene = scene_with_materials();
  FenceLayout f;  // posts at y = -5, 0, 5 (8 cm wide), 1.2 m high, along y at x = 0
  f.start_o_m = Vec3(0, -5, 0);
  f.end_o_m = Vec3(0, 5, 0);
  f.post_spacing_m = 5.0;
  f.bar_count = 0;
  scene.box_groups.push_back(fence_boxes(f));
  const auto hit = first_hit(scene, Ray{Vec3(0, -2, -0.5), Vec3::UnitY()}, 100.0);
  REQUIRE(hit);
  CHECK(hit->range_m == fovx::test::near_exact(2.0 - 0.04));
}

TEST_CASE("the first hit is the nearest of the hits of the single primitives", "[sim][property]") {
  rc::prop("random boxes, cylinders and patches", [] {
    Scene all = scene_with_materials();
    std::vector<Scene> singles;
    const int count = *rc::gen::inRange(1, 6);
    for (int i = 0; i < count; ++i) {
      Scene one = scene_with_materials();
      const Vec3 centre = *vec3_in(-10, 10);
      switch (*rc::gen::inRange(0, 3)) {
        case 0:
          one.boxes.push_back(Box{centre, *vec3_in(0.1, 2), *uniform(-3, 3), i % 4});
          all.boxes.push_back(one.boxes.back());
          break;
        case 1:
          one.cylinders.push_back(VerticalCylinder{centre, *uniform(0.05, 2), *uniform(0.1, 5), i % 4});
          all.cylinders.push_back(one.cylinders.back());
          break;
        default:
          one.patches.push_back(Patch{centre, *vec3_in(-2, 2), *vec3_in(-2, 2), i % 4, false});
          all.patches.push_back(one.patches.back());
      }
      singles.push_back(one);
    }
    const Vec3 direction = *vec3_in(-1, 1);
    RC_PRE(direction.norm() > 0.1);
    const Ray ray{*vec3_in(-15, 15), direction.normalized()};
    double nearest = 100.0;
    for (const Scene& one : singles) {
      if (const auto hit = first_hit(one, ray, 100.0)) nearest = std::min(nearest, hit->range_m);
    }
    const auto hit = first_hit(all, ray, 100.0);
    RC_ASSERT(hit.has_value() == (nearest < 100.0));
    if (hit) {
      RC_ASSERT(std::abs(hit->range_m - nearest) < 1e-12);
      RC_ASSERT(hit->normal_o.dot(ray.direction_o) <= 1e-12);  // the normal faces the ray
      RC_ASSERT(std::abs(hit->normal_o.norm() - 1.0) < 1e-9);
    }
  });
}

TEST_CASE("a texture modulates the grey level within its contrast", "[sim][property]") {
  rc::prop("noise, checker and stripes stay in [1 - c, 1 + c]", [] {
    Texture t;
    t.pattern = static_cast<Texture::Pattern>(*rc::gen::inRange(0, 4));
    t.period_m = *uniform(0.01, 2);
    t.contrast = *uniform(0, 1);
    const double f = texture_factor(t, *rc::gen::inRange(0u, 1000u), Vec2(*uniform(-100, 100), *uniform(-100, 100)));
    RC_ASSERT(f >= 1.0 - t.contrast - 1e-12);
    RC_ASSERT(f <= 1.0 + t.contrast + 1e-12);
  });
}

TEST_CASE("object bounds by hand: a box turned by 90°, a cylinder standing on the ground, a slab for the ground", "[sim][analytic]") {
  Scene scene;
  scene.materials = {Material{"grass", 0.3, 0.45, {}, {}, 0}, Material{"plaster", 0.7, 0.75, {}, {}, 1}};
  scene.grounds.push_back(GroundPlane{0.5, 0, {}});
  scene.boxes.push_back(Box{Vec3(10, 0, -1), Vec3(1, 2, 1), std::numbers::pi / 2, 1});
  scene.cylinders.push_back(VerticalCylinder{Vec3(3, 4, 0), 0.5, 2.0, 1});
  const std::vector<ObjectBounds> b = object_bounds(scene);
  REQUIRE(b.size() == 3);
  CHECK(b[0].name == "ground (grass)");
  CHECK(b[0].min_o_m.z() == 0.5);
  CHECK(b[0].max_o_m.z() == 0.5);
  CHECK(std::isinf(b[0].min_o_m.x()));
  CHECK(b[1].name == "box (plaster)");
  CHECK((b[1].min_o_m - Vec3(8, -1, -2)).norm() < 1e-12);  // turned by 90°: 2 north, 1 east
  CHECK((b[1].max_o_m - Vec3(12, 1, 0)).norm() < 1e-12);
  CHECK((b[2].min_o_m - Vec3(2.5, 3.5, -2)).norm() < 1e-12);  // NED: its top is 2 m up
  CHECK((b[2].max_o_m - Vec3(3.5, 4.5, 0)).norm() < 1e-12);
}

namespace {

GroundPlane meadow_like_relief() {
  return GroundPlane{0.27, 1, {ground_undulation(0.08, 60.0, 0.35, 0.0), ground_undulation(0.04, 12.0, 1.75, 0.7)}};
}

}  // namespace

TEST_CASE("a ground with relief is met where the relief is, by hand", "[sim][analytic]") {
  Scene scene = scene_with_materials();
  scene.grounds.push_back(GroundPlane{0.5, 1, {ground_undulation(0.1, 8.0, 0.0, 0.0)}});
  // Straight down at north = 2 m (a quarter wavelength): the crest of the sine, 0.1 m lower in NED.
  const auto down = first_hit(scene, Ray{Vec3(2, 3, -5), Vec3(0, 0, 1)}, 100.0);
  REQUIRE(down);
  CHECK(down->range_m == Approx(5.6).margin(1e-8));
  // At north = 0 the ground falls by 2π·0.1/8 per metre north: the normal leans north by atan of it.
  const auto slope = first_hit(scene, Ray{Vec3(0, 0, -5), Vec3(0, 0, 1)}, 100.0);
  REQUIRE(slope);
  const double s = 2.0 * test::kPi * 0.1 / 8.0;
  CHECK(slope->normal_o.isApprox(Vec3(s, 0, -1).normalized(), 1e-9));
  CHECK(ground_down_at(scene.grounds[0], 6.0, -4.0) == Approx(0.4).margin(1e-12));
  const std::vector<ObjectBounds> bounds = object_bounds(scene);
  CHECK(bounds[0].min_o_m.z() == Approx(0.4));
  CHECK(bounds[0].max_o_m.z() == Approx(0.6));
}

TEST_CASE("a ray meets a relief at its first crossing: on the surface, above it all the way before", "[sim][property]") {
  rc::prop("first crossing", [] {
    Scene scene = scene_with_materials();
    scene.grounds.push_back(meadow_like_relief());
    const double elevation = *uniform(0.02, 1.5);  // rad below the horizon: grazing to steep
    const double azimuth = *uniform(-3.14, 3.14);
    const Vec3 origin(*uniform(-20.0, 40.0), *uniform(-20.0, 20.0), *uniform(-8.0, -1.0));
    const Ray ray{origin, Vec3(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation))};
    const auto hit = first_hit(scene, ray, 1e3);
    RC_ASSERT(hit.has_value());
    const Vec3 p = origin + hit->range_m * ray.direction_o;
    RC_ASSERT(std::abs(p.z() - ground_down_at(scene.grounds[0], p.x(), p.y())) < 1e-6);
    for (int k = 1; k < 200; ++k) {
      const Vec3 q = origin + (hit->range_m * k / 200.0) * ray.direction_o;
      RC_ASSERT(q.z() < ground_down_at(scene.grounds[0], q.x(), q.y()));
    }
  });
}

TEST_CASE("a patch on the ground follows the relief", "[sim][analytic]") {
  Scene scene = scene_with_materials();
  scene.grounds.push_back(meadow_like_relief());
  scene.patches.push_back(Patch{Vec3(15, 0.5, 0.27), Vec3(10, 0, 0), Vec3(0, 0.025, 0), 2, true});
  for (const double north : {6.0, 11.0, 17.5, 24.0}) {
    const auto hit = first_hit(scene, Ray{Vec3(north, 0.5, -6), Vec3(0, 0, 1)}, 100.0);
    REQUIRE(hit);
    CHECK(hit->material == 2);
    CHECK(hit->range_m == Approx(6.0 + ground_down_at(scene.grounds[0], north, 0.5)).margin(1e-8));
  }
  const auto beside = first_hit(scene, Ray{Vec3(15, 0.6, -6), Vec3(0, 0, 1)}, 100.0);
  REQUIRE(beside);
  CHECK(beside->material == 1);
}
