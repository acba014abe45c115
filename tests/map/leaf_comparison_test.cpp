// Two trees compared cell by cell at leaf depth, however they pruned (spec/3.2-free-marking.md,
// "Comparing two trees cell by cell").
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <map>

#include "fovx/map/leaf_comparison.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;

namespace {

using KeyTuple = std::array<int, 3>;

// The eight cells of the leaf-depth block whose lowest corner is key (x0, y0, z0), all even.
std::vector<octomap::OcTreeKey> block(unsigned x0, unsigned y0, unsigned z0) {
  std::vector<octomap::OcTreeKey> keys;
  for (unsigned i = 0; i < 8; ++i) {
    keys.emplace_back(static_cast<octomap::key_type>(x0 + (i & 1)), static_cast<octomap::key_type>(y0 + ((i >> 1) & 1)),
                      static_cast<octomap::key_type>(z0 + ((i >> 2) & 1)));
  }
  return keys;
}

// Every leaf-depth cell of the regions, with the two trees' values.
std::map<KeyTuple, std::pair<std::optional<float>, std::optional<float>>> expanded(const octomap::OcTree& a, const octomap::OcTree& b) {
  std::map<KeyTuple, std::pair<std::optional<float>, std::optional<float>>> cells;
  for_each_known_region(a, b, [&](const CellRegion& r) {
    const int half = static_cast<int>(1u << (16 - r.depth)) / 2;
    const int lo = r.depth == 16 ? 0 : -half;
    const int hi = r.depth == 16 ? 1 : half;
    for (int dx = lo; dx < hi; ++dx) {
      for (int dy = lo; dy < hi; ++dy) {
        for (int dz = lo; dz < hi; ++dz) {
          const KeyTuple k{r.key[0] + dx, r.key[1] + dy, r.key[2] + dz};
          REQUIRE(cells.count(k) == 0);  // no cell twice
          cells[k] = {r.log_odds_a, r.log_odds_b};
        }
      }
    }
  });
  return cells;
}

}  // namespace

TEST_CASE("a pruned block against the same block unpruned, cell by cell", "[map][analytic]") {
  octomap::OcTree a(0.5), b(0.5);
  const auto keys = block(32768, 32768, 32768);
  for (const auto& k : keys) {
    a.updateNode(k, 1.0f);
    b.updateNode(k, 1.0f);
  }
  b.updateNode(keys[5], 0.5f);                                   // b cannot prune: one cell differs
  b.updateNode(octomap::OcTreeKey(32800, 32768, 32768), -2.0f);  // and b knows a cell a does not
  a.prune();
  REQUIRE(a.getNumLeafNodes() == 1);  // the block is one leaf of depth 15 in a
  REQUIRE(b.getNumLeafNodes() == 9);
  const auto cells = expanded(a, b);
  REQUIRE(cells.size() == 9);
  CHECK(cells.at({32768, 32768, 32768}) == std::make_pair(std::optional<float>(1.0f), std::optional<float>(1.0f)));
  const auto& k5 = keys[5];
  CHECK(cells.at({k5[0], k5[1], k5[2]}).second == std::optional<float>(1.5f));
  CHECK(cells.at({k5[0], k5[1], k5[2]}).first == std::optional<float>(1.0f));
  CHECK_FALSE(cells.at({32800, 32768, 32768}).first.has_value());
  CHECK(known_cell_counts(a).known == 8);
  CHECK(known_cell_counts(b).occupied == 8);
  CHECK(known_cell_counts(b).known == 9);
  octomap::OcTree coarse(1.0);
  CHECK(fovx::test::rejected_argument([&] { for_each_known_region(a, coarse, [](const CellRegion&) {}); }) == "b");
}

TEST_CASE("the regions cover each known cell once with the value a search finds", "[map][property]") {
  rc::prop("random cells in two trees, pruned or not", [] {
    octomap::OcTree a(0.25), b(0.25);
    std::vector<octomap::OcTreeKey> written;
    const int count = *rc::gen::inRange(1, 40);
    for (int k = 0; k < count; ++k) {
      const auto base = block(32760 + 2 * static_cast<unsigned>(*rc::gen::inRange(0, 8)),
                              32768 + 2 * static_cast<unsigned>(*rc::gen::inRange(0, 4)), 32768);
      const float value = *rc::gen::element(-1.0f, 2.0f);
      octomap::OcTree& tree = *rc::gen::arbitrary<bool>() ? a : b;
      // Sometimes a whole block with one value (which may prune), sometimes one cell.
      if (*rc::gen::arbitrary<bool>()) {
        for (const auto& key : base) tree.setNodeValue(key, value);
        written.insert(written.end(), base.begin(), base.end());
      } else {
        tree.setNodeValue(base[3], value);
        written.push_back(base[3]);
      }
    }
    if (*rc::gen::arbitrary<bool>()) a.prune();
    const auto cells = expanded(a, b);
    for (const auto& key : written) {
      const auto& [va, vb] = cells.at({key[0], key[1], key[2]});
      const octomap::OcTreeNode* na = a.search(key);
      const octomap::OcTreeNode* nb = b.search(key);
      RC_ASSERT(va.has_value() == (na != nullptr));
      RC_ASSERT(vb.has_value() == (nb != nullptr));
      if (na) RC_ASSERT(*va == na->getLogOdds());
      if (nb) RC_ASSERT(*vb == nb->getLogOdds());
    }
    long long known_a = 0;
    for (const auto& [key, values] : cells) known_a += values.first.has_value();
    RC_ASSERT(known_a == known_cell_counts(a).known);
  });
}
