// spec: ALG-extension-ceiling
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>

#include "fovx/validation/extension_ceiling.hpp"
#include "fovx/validation/validation_trees.hpp"
#include "support/geometry_generators.hpp"

using namespace fovx;

namespace {

// Cells at 0.5 m by their indices (x, y, z).
OccupiedCells cells_at(const std::vector<std::array<int, 3>>& indices) {
  std::vector<Vec3> points;
  for (const auto& i : indices) points.emplace_back(0.5 * i[0] + 0.25, 0.5 * i[1] + 0.25, 0.5 * i[2] + 0.25);
  return cells_of_points(points, 0.5);
}

OccupiedCells row(const std::vector<int>& xs) {
  std::vector<std::array<int, 3>> indices;
  for (const int x : xs) indices.push_back({x, 0, 0});
  return cells_at(indices);
}

}  // namespace

TEST_CASE("the ceiling by hand: the plane cells the camera saw beyond OT_T, and what a perfect map scores",
          "[ALG-extension-ceiling][analytic]") {
  // OT_T {0, 1}; OT_S adds {2, 3, 4, 5}; the camera saw {1, 3, 4} on the plane and an obstacle at 9;
  // the laser's beams met {0, 1}; the fused map holds {0, 1, 3, 7}.
  const CeilingSignals s{row({0, 1}), row({0, 1, 2, 3, 4, 5}), row({1, 3, 4, 9}), row({9}), row({0, 1})};
  const ExtensionCeiling c = extension_ceiling(s);
  CHECK(c.n_t == 2);
  CHECK(c.plane_beyond_ot_t == 4);
  CHECK(c.seen_plane == 2);
  CHECK(c.camera_only_obstacles == 1);
  CHECK(c.attainable_d_s_f_printed == 2.0);  // (2 + 2)/2
  CHECK(share_of_ceiling(s, row({0, 1, 3, 7})) == 0.5);
  CHECK(std::isnan(share_of_ceiling(CeilingSignals{row({0}), row({0, 1}), row({0}), row({}), row({})}, row({1}))));
  CHECK_THROWS_WITH(extension_ceiling(CeilingSignals{row({0, 1}), row({0, 2}), row({}), row({}), row({})}),
                    Catch::Contains("signals.ot_s"));
  CHECK_THROWS_WITH(extension_ceiling(CeilingSignals{row({}), row({0}), row({}), row({}), row({})}), Catch::Contains("signals.ot_t"));
  OccupiedCells coarse = cells_of_points({Vec3(0.1, 0.1, 0.1)}, 1.0);
  CHECK_THROWS_WITH(share_of_ceiling(s, coarse), Catch::Contains("fused"));
}

TEST_CASE("the ceiling of a hand-made scene: a camera looking down on a flat ground sees 16 cells, 4 of them OT_T's",
          "[ALG-extension-ceiling][analytic]") {
  // 4 × 4 px at f = 1 px, principal point in the middle, looking straight down (camera z = o's z) from
  // 2.25 m above a flat ground: the pixel centres' rays (u − 1.5, v − 1.5, 1) meet it at ±1.125 m and
  // ±3.375 m north and east, in the cells of indices −7, −3, 2, 6 of the layer z ∈ [2.0, 2.5).
  Camera camera;
  camera.width_px = camera.height_px = 4;
  camera.fx_px = camera.fy_px = 1.0;
  camera.cx_px = camera.cy_px = 1.5;
  const PixelGrid grid = pixel_grid(camera);
  cv::Mat range(4, 4, CV_32FC1);
  for (int v = 0; v < 4; ++v) {
    for (int u = 0; u < 4; ++u) range.at<float>(v, u) = static_cast<float>(2.25 / grid.ray_c[static_cast<std::size_t>(v * 4 + u)].z());
  }
  const OccupiedCells seen = cells_of_points(camera_true_points_o(grid, range, Mat4::Identity(), TrueViewSampling{1, 30.0}), 0.5);
  REQUIRE(seen.count() == 16);
  // OT_T: the ground's cells at north index 2; OT_S: the whole layer over 16 × 16 columns.
  std::vector<std::array<int, 3>> ot_t, ot_s;
  for (int e = -8; e < 8; ++e) {
    for (int n = -8; n < 8; ++n) ot_s.push_back({n, e, 4});
  }
  for (const int e : {-7, -3, 2, 6}) ot_t.push_back({2, e, 4});
  const CeilingSignals s{cells_at(ot_t), cells_at(ot_s), seen, row({}), cells_at(ot_t)};
  const ExtensionCeiling c = extension_ceiling(s);
  CHECK(c.plane_beyond_ot_t == 256 - 4);
  CHECK(c.seen_plane == 12);
  CHECK(c.attainable_d_s_f_printed == 4.0);  // (4 + 12)/4
}

TEST_CASE("the ceiling bounds every fused map: its plane hits never exceed the seen plane, the share is a rate",
          "[ALG-extension-ceiling][property]") {
  rc::prop("bounds", [] {
    const auto pick = [](int percent) { return test::random_indices(40, percent); };
    std::vector<int> t = pick(20);
    t.push_back(0);
    std::vector<int> s_cells = t;
    for (const int x : pick(50)) s_cells.push_back(x);
    std::sort(s_cells.begin(), s_cells.end());
    const CeilingSignals s{row(t), row(s_cells), row(pick(60)), row(pick(10)), row(pick(40))};
    const ExtensionCeiling c = extension_ceiling(s);
    RC_ASSERT(c.seen_plane <= c.plane_beyond_ot_t);
    RC_ASSERT(c.attainable_d_s_f_printed >= 1.0);
    const OccupiedCells fused = row(pick(50));
    const double share = share_of_ceiling(s, fused);
    if (c.seen_plane == 0) {
      RC_ASSERT(std::isnan(share));
    } else {
      RC_ASSERT(share >= 0.0 && share <= 1.0);
      // The plane hits of the fused map (n_Pl) that the camera saw cannot exceed the seen plane cells.
      const long long n_pl_seen = std::llround(share * static_cast<double>(c.seen_plane));
      const OccupiedCells plane_hits = difference_of(difference_of(fused, s.ot_t), difference_of(fused, s.ot_s));
      RC_ASSERT(n_pl_seen <= plane_hits.count());
    }
    // Seeing more never lowers the ceiling.
    CeilingSignals more = s;
    more.camera_seen = union_of(s.camera_seen, row(pick(30)));
    RC_ASSERT(extension_ceiling(more).seen_plane >= c.seen_plane);
  });
}
