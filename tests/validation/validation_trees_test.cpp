// spec: ALG-validation-trees, ERR-4.17
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>

#include "fovx/validation/cell_plane_cut.hpp"
#include "fovx/validation/validation_trees.hpp"
#include "support/rejection.hpp"
#include "support/tolerances.hpp"

using namespace fovx;

namespace {

Plane horizontal_plane(double down_m) {
  Plane p;
  p.centroid = Vec3(0.0, 0.0, down_m);
  p.normal = Vec3::UnitZ();
  return p;
}

double cell_centre_z(const octomap::OcTree& tree, std::uint64_t k) { return tree.keyToCoord(unpacked_key(k)).z(); }

}  // namespace

TEST_CASE("a horizontal plane inside a cell row cuts one cell per column, one on the rows' border two",
          "[ALG-validation-trees][ERR-4.17][analytic]") {
  const octomap::OcTree tree(0.5);
  const int n0 = tree.coordToKey(0.1), e0 = tree.coordToKey(0.1);
  const CellColumns region{n0, n0 + 1, e0, e0 + 2};  // 2 × 3 columns
  const OccupiedCells inside = ground_plane_cells(horizontal_plane(0.1), region, 0.5);
  REQUIRE(inside.count() == 6);
  for (const std::uint64_t k : inside.keys) CHECK(cell_centre_z(tree, k) == fovx::test::near_exact(0.25));
  // z = 0 is the border of the rows [−0.5, 0] and [0, 0.5]: the plane touches both (ALG-cell-plane-cut).
  CHECK(ground_plane_cells(horizontal_plane(0.0), region, 0.5).count() == 12);
  CHECK(ground_plane_cells(horizontal_plane(0.1), CellColumns{}, 0.5).count() == 0);
}

TEST_CASE("a steep plane is no ground", "[ALG-validation-trees][analytic]") {
  Plane wall = horizontal_plane(0.0);
  wall.normal = Vec3(1.0, 0.0, 1.0);  // 45° from the vertical: still a ground
  CHECK_NOTHROW(ground_plane_cells(wall, CellColumns{0, 0, 0, 0}, 0.5));
  wall.normal = Vec3(1.0, 0.0, 0.5);
  CHECK_THROWS_WITH(ground_plane_cells(wall, CellColumns{0, 0, 0, 0}, 0.5), Catch::Contains("plane"));
  Plane nowhere = horizontal_plane(0.0);
  nowhere.centroid.x() = NAN;
  CHECK(fovx::test::rejected_argument([&] { ground_plane_cells(nowhere, CellColumns{0, 0, 0, 0}, 0.5); }) == "plane.centroid");
  // A NaN normal is not finite, rather than "no ground".
  Plane undefined = horizontal_plane(0.0);
  undefined.normal.y() = NAN;
  CHECK(fovx::test::rejected_argument([&] { ground_plane_cells(undefined, CellColumns{0, 0, 0, 0}, 0.5); }) == "plane.normal");
}

// The spec's bound of 60°, one tenth of a degree either side: angles such as 45° and 63.4° alone would
// let a limit anywhere between them pass.
TEST_CASE("a plane up to 60° from the vertical is a ground, beyond it none", "[ALG-validation-trees][analytic]") {
  const double degree = std::acos(-1.0) / 180.0;
  for (const double tilt_deg : {0.0, 30.0, 59.9, 60.1, 75.0, 90.0}) {
    Plane p = horizontal_plane(0.0);
    p.normal = Vec3(std::sin(tilt_deg * degree), 0.0, std::cos(tilt_deg * degree));
    INFO("tilt " << tilt_deg << "°");
    if (tilt_deg < 60.0) {
      CHECK_NOTHROW(ground_plane_cells(p, CellColumns{0, 0, 0, 0}, 0.5));
    } else {
      CHECK(fovx::test::rejected_argument([&] { ground_plane_cells(p, CellColumns{0, 0, 0, 0}, 0.5); }) == "plane.normal");
    }
  }
}

TEST_CASE("every cell a tilted plane cuts in the columns is found", "[ALG-validation-trees][property]") {
  rc::prop("planes within 45° of the vertical, against ALG-cell-plane-cut on every cell of the box", [] {
    const double nx = *rc::gen::inRange(-70, 71) / 100.0, ny = *rc::gen::inRange(-70, 71) / 100.0;  // tilt below 45°
    Plane p = horizontal_plane(*rc::gen::inRange(-100, 101) / 100.0);
    p.normal = Vec3(nx, ny, 1.0);
    const octomap::OcTree tree(0.5);
    const int k0 = tree.coordToKey(0.0);
    const CellColumns region{k0 - 2, k0 + 2, k0 - 2, k0 + 2};
    const OccupiedCells found = ground_plane_cells(p, region, 0.5);
    long long expected = 0;
    for (int kn = k0 - 2; kn <= k0 + 2; ++kn)
      for (int ke = k0 - 2; ke <= k0 + 2; ++ke)
        for (int kd = k0 - 12; kd <= k0 + 12; ++kd) {
          const Vec3 c(tree.keyToCoord(static_cast<octomap::key_type>(kn)), tree.keyToCoord(static_cast<octomap::key_type>(ke)),
                       tree.keyToCoord(static_cast<octomap::key_type>(kd)));
          expected += plane_cuts_cell(c, 0.5, p.centroid, p.normal.normalized());
        }
    RC_ASSERT(found.count() == expected);
  });
}

TEST_CASE("the known columns of a tree bound its cells", "[ALG-validation-trees][analytic]") {
  octomap::OcTree tree(0.5);
  CHECK(known_columns(tree).empty());
  tree.setNodeValue(octomap::point3d(0.25f, 0.25f, 3.0f), -0.4f);
  tree.setNodeValue(octomap::point3d(2.25f, -1.25f, 0.0f), 1.4f);
  const CellColumns box = known_columns(tree);
  CHECK(box.min_north == tree.coordToKey(0.25));
  CHECK(box.max_north == tree.coordToKey(2.25));
  CHECK(box.min_east == tree.coordToKey(-1.25));
  CHECK(box.max_east == tree.coordToKey(0.25));
  const CellColumns wider = columns_union(box, CellColumns{0, 1, 0, 1});
  CHECK(wider.min_north == 0);
  CHECK(wider.max_east == box.max_east);
}

TEST_CASE("a true range image gives its points along the pixels' rays, sampled and bounded", "[ALG-validation-trees][analytic]") {
  Camera camera;
  camera.width_px = 4;
  camera.height_px = 2;
  camera.cx_px = 1.5;
  camera.cy_px = 0.5;
  const PixelGrid grid = pixel_grid(camera);
  cv::Mat range(2, 4, CV_32FC1, cv::Scalar(std::nanf("")));
  range.at<float>(0, 0) = 10.0f;
  range.at<float>(0, 2) = 40.0f;  // beyond the maximum range
  range.at<float>(1, 2) = 5.0f;
  range.at<float>(0, 1) = 7.0f;  // off the grid of step 2
  Mat4 T = Mat4::Identity();
  T(0, 3) = 1.0;
  const std::vector<Vec3> points = camera_true_points_o(grid, range, T, TrueViewSampling{2, 30.0});
  REQUIRE(points.size() == 1);
  CHECK((points[0] - (Vec3(1, 0, 0) + 10.0 * grid.ray_c[0])).norm() < 1e-9);
  // Row 1 is on the grid of step 1, and so is column 1.
  CHECK(camera_true_points_o(grid, range, T, TrueViewSampling{1, 30.0}).size() == 3);
  CHECK_THROWS_WITH(camera_true_points_o(grid, cv::Mat(2, 3, CV_32FC1), T, TrueViewSampling{}), Catch::Contains("true_range_m"));
  CHECK_THROWS_WITH(camera_true_points_o(grid, range, T, TrueViewSampling{0, 30.0}), Catch::Contains("step_px"));
}

TEST_CASE("a ground's normal of huge components is the direction it has, and a wall's is named as the normal",
          "[ALG-validation-trees][bad-input]") {
  // ‖n‖² overflows for components of 10³⁰⁰: normalised as Eigen's normalized() does, the normal was the
  // zero vector and every such plane "no ground".
  Plane huge = horizontal_plane(0.1);
  huge.normal = Vec3(1e300, 0.0, 2e300);
  Plane ordinary = horizontal_plane(0.1);
  ordinary.normal = Vec3(1.0, 0.0, 2.0);
  const CellColumns region{0, 3, 0, 3};
  CHECK(ground_plane_cells(huge, region, 0.5).keys == ground_plane_cells(ordinary, region, 0.5).keys);
  Plane wall = horizontal_plane(0.0);
  wall.normal = Vec3(1e308, 0.0, 1.0);
  CHECK(fovx::test::rejected_argument([&] { ground_plane_cells(wall, region, 0.5); }) == "plane.normal");
  wall.normal = Vec3::Zero();
  CHECK(fovx::test::rejected_argument([&] { ground_plane_cells(wall, region, 0.5); }) == "plane.normal");
}
