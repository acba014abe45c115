// spec: ALG-contingency-table, ALG-detection-curves, ERR-4.21
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numeric>

#include "fovx/validation/detection_curves.hpp"
#include "fovx/validation/detection_measures.hpp"
#include "fovx/validation/occupied_cells.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;

namespace {

constexpr float kOccupied = 1.386f, kFree = -0.405f;  // l(0.8), l(0.4)

octomap::point3d centre(int x, int y, int z) {
  return octomap::point3d(0.5f * static_cast<float>(x) + 0.25f, 0.5f * static_cast<float>(y) + 0.25f, 0.5f * static_cast<float>(z) + 0.25f);
}

// Cells along x at 0.5 m, by their x index.
OccupiedCells cells_at(const std::vector<int>& xs) {
  std::vector<Vec3> points;
  for (const int x : xs) points.emplace_back(0.5 * x + 0.25, 0.25, 0.25);
  return cells_of_points(points, 0.5);
}

}  // namespace

TEST_CASE("a pruned occupied block gives its eight cells, free cells none", "[ALG-contingency-table][analytic]") {
  octomap::OcTree tree(0.5);
  for (int k = 0; k < 8; ++k) tree.setNodeValue(centre(k & 1, (k >> 1) & 1, (k >> 2) & 1), kOccupied);
  tree.setNodeValue(centre(5, 5, 5), kFree);
  tree.prune();
  const OccupiedCells cells = occupied_cells(tree);
  CHECK(cells.count() == 8);
  CHECK(cells.resolution_m == 0.5);
  CHECK(std::is_sorted(cells.keys.begin(), cells.keys.end()));
  for (int k = 0; k < 8; ++k) {
    const octomap::OcTreeKey key = tree.coordToKey(centre(k & 1, (k >> 1) & 1, (k >> 2) & 1));
    CHECK(std::binary_search(cells.keys.begin(), cells.keys.end(), packed_key(key)));
    CHECK(unpacked_key(packed_key(key)) == key);
  }
}

TEST_CASE("points in one cell give one cell, and bad points are named", "[ALG-contingency-table][analytic]") {
  const OccupiedCells cells = cells_of_points({Vec3(0.1, 0.1, 0.1), Vec3(0.4, 0.2, 0.3), Vec3(0.6, 0.1, 0.1)}, 0.5);
  CHECK(cells.count() == 2);
  CHECK_THROWS_WITH(cells_of_points({Vec3(std::nan(""), 0, 0)}, 0.5), Catch::Contains("points_o"));
  // Far beyond the tree: OctoMap's own check would cast 2e300 to int first (undefined).
  CHECK_THROWS_WITH(cells_of_points({Vec3(0, 1e300, 0)}, 0.5), Catch::Contains("points_o"));
  CHECK_THROWS_WITH(cells_of_points({Vec3(0, 0, 16384.0)}, 0.5), Catch::Contains("points_o"));
  CHECK(cells_of_points({Vec3(0, 0, 16383.9)}, 0.5).count() == 1);
  CHECK_THROWS_WITH(cells_of_points({}, 0.0), Catch::Contains("resolution_m"));
  CHECK_THROWS_WITH(union_of(cells, cells_of_points({}, 0.25)), Catch::Contains("b"));
}

TEST_CASE("the table of the occupied cells is the table of the trees", "[ALG-contingency-table][property]") {
  rc::prop("random trees in a 4 × 4 × 4 box, pruned or not", [] {
    const auto random_tree = [] {
      octomap::OcTree t(0.5);
      for (int x = 0; x < 4; ++x)
        for (int y = 0; y < 4; ++y)
          for (int z = 0; z < 4; ++z) {
            const int state = *rc::gen::inRange(0, 3);  // unknown, free, occupied
            if (state > 0) t.setNodeValue(centre(x, y, z), state == 2 ? kOccupied : kFree);
          }
      t.updateInnerOccupancy();
      if (*rc::gen::arbitrary<bool>()) t.prune();
      return t;
    };
    const octomap::OcTree test = random_tree(), signal = random_tree();
    const ContingencyTable expected = contingency_table(test, signal);
    const ContingencyTable t = contingency_table(occupied_cells(test), occupied_cells(signal), expected.n);
    RC_ASSERT(t.n_hi == expected.n_hi);
    RC_ASSERT(t.n_fa == expected.n_fa);
    RC_ASSERT(t.n_tr == expected.n_tr);
    const OccupiedCells u = union_of(occupied_cells(test), occupied_cells(signal));
    RC_ASSERT(u.count() == t.n_occ() + t.n_tr - t.n_hi);  // |A ∪ B| = |A| + |B| − |A ∩ B|
  });
}

TEST_CASE("a signal tree made of cells holds exactly them", "[ALG-validation-trees][analytic]") {
  const OccupiedCells cells = cells_at({0, 3, 7});
  const auto tree = tree_of(cells, kOccupied);
  CHECK(occupied_cells(*tree).keys == cells.keys);
}

TEST_CASE("the curves count the plane's hits as OT_S's hits beyond OT_T's, by hand", "[ALG-detection-curves][ERR-4.21][analytic]") {
  // OT_T = {0, 1}, OT_S = OT_T + the plane's {2, 3}; after the scan the fused map holds {0, 2, 4}.
  const ValidationSignals signals{cells_at({0, 1}), cells_at({0, 1, 2, 3}), cells_at({0, 2, 5})};
  const IncrementCells inc{7, 0.175, cells_at({0, 1}), cells_at({0, 2, 4})};
  const std::vector<DetectionRow> rows = detection_curves({inc}, signals, 12);
  REQUIRE(rows.size() == 1);
  const DetectionRow& r = rows[0];
  CHECK(r.scan == 7);
  CHECK(r.t_l.n_hi == 2);
  CHECK(r.t_l.n_fa == 0);
  CHECK(r.t_f.n_hi == 1);  // cell 0
  CHECK(r.t_f.n_fa == 2);  // 2 and 4 are no laser obstacles
  CHECK(r.s_f.n_hi == 2);  // 0 and the plane's 2
  CHECK(r.s_f.n_fa == 1);
  CHECK(r.s_f.n_tr == 4);
  CHECK(r.n_pl() == 1);
  CHECK(r.g_f->n_hi == 2);
  CHECK(r.g_l->n_hi == 1);
  CHECK(r.t_f.n == 68719476736LL);
  // As printed, d'_S,F divides the hits on OT_S by OT_T's n_Tr (ERR-4.21): (1 + 1)/2 − 1/(8^12 − 2).
  CHECK(printed_d_prime_s_f(r) == Approx(1.0 - 1.0 / (68719476736.0 - 2.0)).epsilon(1e-15));
  CHECK(hit_rate_minus_false_alarm_rate(r.s_f) == Approx(0.5 - 1.0 / (68719476736.0 - 4.0)).epsilon(1e-15));  // the rate over n_S
  CHECK_THROWS_WITH(detection_curves({inc}, ValidationSignals{cells_at({0, 1}), cells_at({0, 2}), std::nullopt}),
                    Catch::Contains("signals.ot_s"));
  CHECK_THROWS_WITH(detection_curves({inc}, signals, 0), Catch::Contains("tree_height"));
}

TEST_CASE("a tree height whose 8^h leaves cannot hold the occupied cells is named, at that limit", "[ALG-detection-curves][bad-input]") {
  // h = 1 is a volume of 8 cells: eight occupied cells fit, nine do not, in a signal or an increment.
  const auto cells = [](int count) {
    std::vector<int> xs(static_cast<std::size_t>(count));
    std::iota(xs.begin(), xs.end(), 0);
    return cells_at(xs);
  };
  const IncrementCells inc{1, 0.1, cells(1), cells(1)};
  CHECK(detection_curves({inc}, ValidationSignals{cells(1), cells(8), std::nullopt}, 1).front().s_f.n == 8);
  CHECK(fovx::test::rejected_argument([&] {
          detection_curves({inc}, ValidationSignals{cells(1), cells(9), std::nullopt}, 1);
        }) == "tree_height");
  const IncrementCells crowded{1, 0.1, cells(1), cells(9)};
  CHECK(fovx::test::rejected_argument([&] {
          detection_curves({crowded}, ValidationSignals{cells(1), cells(8), std::nullopt}, 1);
        }) == "tree_height");
}

TEST_CASE("n_Pl is the number of fused cells on the plane's cells, every row its own increment", "[ALG-detection-curves][property]") {
  rc::prop("random cells along a line", [] {
    const auto random_cells = [](int percent) { return test::random_indices(40, percent); };
    const std::vector<int> t = random_cells(30), plane = random_cells(30);
    std::vector<int> s = t;
    s.insert(s.end(), plane.begin(), plane.end());
    const ValidationSignals signals{cells_at(t), cells_at(s), std::nullopt};
    std::vector<IncrementCells> increments;
    for (int i = 0; i < 3; ++i) increments.push_back(IncrementCells{i, 0.025 * i, cells_at(random_cells(20)), cells_at(random_cells(40))});
    const std::vector<DetectionRow> rows = detection_curves(increments, signals);
    RC_ASSERT(rows.size() == increments.size());
    const auto has = [](const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); };
    for (std::size_t i = 0; i < rows.size(); ++i) {
      long long on_plane_only = 0;
      for (const std::uint64_t k : increments[i].fused.keys) {
        const int x = static_cast<int>(std::floor(octomap::OcTree(0.5).keyToCoord(unpacked_key(k)).x() / 0.5));
        on_plane_only += has(plane, x) && !has(t, x);
      }
      RC_ASSERT(rows[i].n_pl() == on_plane_only);
      RC_ASSERT(rows[i].scan == increments[i].scan);
      RC_ASSERT(!rows[i].g_f.has_value());
      RC_ASSERT(rows[i].t_f.n_hi + rows[i].t_f.n_fa == increments[i].fused.count());
    }
  });
}

TEST_CASE("the cells overlapping a box, and the cells of one set not in another, by hand", "[ALG-validation-trees][analytic]") {
  const OccupiedCells cells = cells_at({0, 1, 2, 3, 4});  // cubes [0.5x, 0.5x + 0.5] along x
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(cells_in_box(cells, Vec3(0.6, -inf, -inf), Vec3(1.4, inf, inf)).keys == cells_at({1, 2}).keys);
  CHECK(cells_in_box(cells, Vec3(1.0, 0.0, 0.0), Vec3(1.0, 0.0, 0.0)).keys == cells_at({1, 2}).keys);  // a touching point
  CHECK(cells_in_box(cells, Vec3(0.0, 0.6, 0.0), Vec3(3.0, 1.0, 1.0)).count() == 0);
  CHECK(difference_of(cells, cells_at({1, 3, 7})).keys == cells_at({0, 2, 4}).keys);
}
