// What a map keeps of a scene's vertical cylinders (the goal posts): cells of true hits above the
// ground's cells, and how many a map holds occupied.
#include <catch2/catch.hpp>

#include "fovx/pipeline/cylinder_cells.hpp"

using namespace fovx;

namespace {

// A ground at down = 0 and one post, r = 5 cm, 2 m tall, at (20.25, 2.25) (a 0.5 m cell's centre).
sim::Scene post_scene() {
  sim::Scene scene;
  scene.materials.push_back(sim::Material{});
  scene.materials.back().name = "post";
  scene.grounds.push_back(sim::GroundPlane{0.0, 0, {}});
  scene.cylinders.push_back(sim::VerticalCylinder{Vec3(20.25, 2.25, 0.0), 0.05, 2.0, 0});
  return scene;
}

}  // namespace

TEST_CASE("a post's seen cells are those of its hits above the ground's layer, by hand", "[analytic]") {
  const sim::Scene scene = post_scene();
  // Hits on the post at 0.1, 0.7, 0.8 and 1.9 m up, one on the ground beside it, one far away.
  const std::vector<Vec3> hits{Vec3(20.2, 2.25, -0.1), Vec3(20.2, 2.25, -0.7), Vec3(20.25, 2.3, -0.8),
                               Vec3(20.3, 2.25, -1.9), Vec3(21.0, 2.25, 0.0),  Vec3(40.0, 0.0, -0.2)};
  const std::vector<CylinderCells> cylinders = seen_cylinder_cells(scene, hits, 0.5);
  REQUIRE(cylinders.size() == 1);
  CHECK(cylinders[0].name == "cylinder (post)");
  // The cell [0, 0.5) m up touches the ground (down = 0 is its face): it counts for the ground. The
  // hits at 0.7 and 0.8 m share the cell [0.5, 1); 1.9 m lies in [1.5, 2).
  CHECK(cylinders[0].seen.count() == 2);
  const OccupiedCells one = cells_of_points({Vec3(20.25, 2.25, -0.75)}, 0.5);
  CHECK(occupied_count(cylinders[0].seen, one) == 1);
  CHECK(occupied_count(cylinders[0].seen, cells_of_points({Vec3(20.25, 2.25, -1.25)}, 0.5)) == 0);
}

TEST_CASE("a scene without cylinders has none to count", "[analytic]") {
  sim::Scene scene = post_scene();
  scene.cylinders.clear();
  CHECK(seen_cylinder_cells(scene, {Vec3(20.2, 2.25, -0.7)}, 0.5).empty());
}
