// spec: ALG-contingency-table, ERR-4.14
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "fovx/validation/contingency_table.hpp"

using namespace fovx;

namespace {

constexpr double kOccupied = 1.386, kFree = -0.405;  // l(0.8), l(0.4)

// A tree of 0.5 m cells with the given cells' log-odds, at integer cell coordinates.
octomap::OcTree tree_of(const std::vector<std::pair<std::array<int, 3>, double>>& cells) {
  octomap::OcTree t(0.5);
  for (const auto& [c, l] : cells)
    t.setNodeValue(octomap::point3d(0.5f * static_cast<float>(c[0]) + 0.25f, 0.5f * static_cast<float>(c[1]) + 0.25f,
                                    0.5f * static_cast<float>(c[2]) + 0.25f),
                   static_cast<float>(l));
  t.updateInnerOccupancy();
  return t;
}

}  // namespace

TEST_CASE("two small trees give the table by hand", "[ALG-contingency-table][ERR-4.14][analytic]") {
  // test: A occupied, B occupied, C free; signal: B occupied, D occupied, A free, E free.
  const octomap::OcTree test = tree_of({{{0, 0, 0}, kOccupied}, {{1, 0, 0}, kOccupied}, {{2, 0, 0}, kFree}});
  const octomap::OcTree signal = tree_of({{{1, 0, 0}, kOccupied}, {{3, 0, 0}, kOccupied}, {{0, 0, 0}, kFree}, {{4, 0, 0}, kFree}});
  const ContingencyTable t = contingency_table(test, signal);
  CHECK(t.n_hi == 1);
  CHECK(t.n_fa == 1);
  CHECK(t.n_tr == 2);
  CHECK(t.n_occ() == 2);
  CHECK(t.misses() == 1);
  CHECK(t.n == 68719476736LL);  // 8^12: the print's leaves of a tree of height 12 (ERR-4.14)
  CHECK(contingency_table(test, signal, TableOptions{TableVolume::known_volume, 12}).n == 5);  // A … E
  CHECK(contingency_table(test, signal, TableOptions{TableVolume::tree_leaves, 10}).n == 1073741824LL);
  CHECK_THROWS_WITH(contingency_table(test, octomap::OcTree(0.25)), Catch::Contains("signal"));
  CHECK_THROWS_WITH(contingency_table(test, signal, TableOptions{TableVolume::tree_leaves, 17}), Catch::Contains("tree_height"));
}

TEST_CASE("a tree height whose 8^h leaves are fewer than the known cells is rejected, at that limit",
          "[ALG-contingency-table][bad-input]") {
  // h = 1 is a volume of 8 cells. Eight known cells fit; a ninth would leave a negative number of correct
  // rejections, n − n_Occ − misses.
  std::vector<std::pair<std::array<int, 3>, double>> eight;
  for (int x = 0; x < 8; ++x) eight.push_back({{x, 0, 0}, kOccupied});
  const octomap::OcTree signal = tree_of({{{0, 0, 0}, kOccupied}});
  CHECK(contingency_table(tree_of(eight), signal, TableOptions{TableVolume::tree_leaves, 1}).n == 8);
  eight.push_back({{8, 0, 0}, kFree});
  CHECK_THROWS_WITH(contingency_table(tree_of(eight), signal, TableOptions{TableVolume::tree_leaves, 1}),
                    Catch::Contains("options.tree_height") && Catch::Contains("9 cells the trees know"));
}

TEST_CASE("a pruned block of the signal counts every cell it covers", "[ALG-contingency-table][analytic]") {
  std::vector<std::pair<std::array<int, 3>, double>> block;
  for (int k = 0; k < 8; ++k) block.push_back({{k & 1, (k >> 1) & 1, (k >> 2) & 1}, kOccupied});
  octomap::OcTree signal = tree_of(block);
  signal.prune();
  const ContingencyTable t = contingency_table(tree_of({{{1, 1, 1}, kOccupied}, {{5, 5, 5}, kOccupied}}), signal);
  CHECK(t.n_tr == 8);
  CHECK(t.n_hi == 1);
  CHECK(t.n_fa == 1);
}

TEST_CASE("the table counts what a cell-by-cell look-up counts", "[ALG-contingency-table][property]") {
  rc::prop("random trees in a 4 × 4 × 4 box, pruned or not", [] {
    const auto random_tree = [] {
      std::vector<std::pair<std::array<int, 3>, double>> cells;
      for (int x = 0; x < 4; ++x)
        for (int y = 0; y < 4; ++y)
          for (int z = 0; z < 4; ++z) {
            const int state = *rc::gen::inRange(0, 3);  // unknown, free, occupied
            if (state > 0) cells.push_back({{x, y, z}, state == 2 ? kOccupied : kFree});
          }
      octomap::OcTree t = tree_of(cells);
      if (*rc::gen::arbitrary<bool>()) t.prune();
      return t;
    };
    const octomap::OcTree test = random_tree(), signal = random_tree();
    ContingencyTable expected;
    long long known = 0;
    for (int x = 0; x < 4; ++x)
      for (int y = 0; y < 4; ++y)
        for (int z = 0; z < 4; ++z) {
          const octomap::point3d p(0.5f * static_cast<float>(x) + 0.25f, 0.5f * static_cast<float>(y) + 0.25f,
                                   0.5f * static_cast<float>(z) + 0.25f);
          const auto* a = test.search(p);
          const auto* b = signal.search(p);
          const bool in_a = a && test.isNodeOccupied(a), in_b = b && signal.isNodeOccupied(b);
          known += (a || b) ? 1 : 0;
          expected.n_tr += in_b;
          expected.n_hi += in_a && in_b;
          expected.n_fa += in_a && !in_b;
        }
    const ContingencyTable t = contingency_table(test, signal, TableOptions{TableVolume::known_volume, 12});
    RC_ASSERT(t.n_tr == expected.n_tr);
    RC_ASSERT(t.n_hi == expected.n_hi);
    RC_ASSERT(t.n_fa == expected.n_fa);
    RC_ASSERT(t.n == known);
    RC_ASSERT(t.correct_rejections() >= 0);
  });
}
