// The map rewritten in ENU (spec/conventions.md, "Maps in ENU"): every node moves from (x, y, z) to
// (y, x, −z) with its value and size, and the rewrite undoes itself.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include <sstream>

#include "fovx/io/stderr_silenced.hpp"
#include "fovx/map/enu_tree.hpp"

using namespace fovx;

namespace {

// The tree as OctoMap writes it: .ot (every node's log-odds) when full, else .bt (leaf states).
std::string file_bytes(const octomap::OcTree& tree, bool full) {
  std::ostringstream bytes;
  const StderrSilenced quiet;  // OctoMap reports " done." for every tree it writes
  full ? tree.write(bytes) : tree.writeBinaryConst(bytes);
  return bytes.str();
}

}  // namespace

TEST_CASE("a cell north, east and below the origin lies east, north and above it in ENU", "[conventions][analytic]") {
  octomap::OcTree ned(0.5);
  // North 1.25 m, east −3.75 m, down 2.25 m: cell centres of 0.5 m cells.
  ned.updateNode(1.25, -3.75, 2.25, true);
  ned.updateNode(0.25, 0.25, -0.25, false);
  const auto enu = tree_in_enu(ned);
  const octomap::OcTreeNode* occupied = enu->search(-3.75, 1.25, -2.25);
  const octomap::OcTreeNode* free_cell = enu->search(0.25, 0.25, 0.25);
  REQUIRE(occupied != nullptr);
  REQUIRE(free_cell != nullptr);
  CHECK(occupied->getLogOdds() == ned.search(1.25, -3.75, 2.25)->getLogOdds());
  CHECK(free_cell->getLogOdds() == ned.search(0.25, 0.25, -0.25)->getLogOdds());
  CHECK(enu->search(1.25, -3.75, 2.25) == nullptr);  // nothing was seen there
  CHECK(enu->size() == ned.size());
  CHECK(enu->getResolution() == ned.getResolution());
}

TEST_CASE("every leaf of a random map keeps its value and depth at (y, x, −z), and twice is the identity", "[conventions][property]") {
  rc::prop("random hits and misses, pruned", [] {
    octomap::OcTree ned(*rc::gen::element(0.1, 0.25, 0.5));
    const int updates = *rc::gen::inRange(1, 300);
    for (int k = 0; k < updates; ++k) {
      const auto c = *rc::gen::container<std::vector<int>>(3, rc::gen::inRange(-40, 40));
      ned.updateNode(c[0] * ned.getResolution(), c[1] * ned.getResolution(), c[2] * ned.getResolution(), *rc::gen::arbitrary<bool>());
    }
    ned.prune();
    const auto enu = tree_in_enu(ned);
    RC_ASSERT(enu->size() == ned.size());
    for (auto it = ned.begin_leafs(); it != ned.end_leafs(); ++it) {
      const octomap::point3d p = it.getCoordinate();
      const octomap::OcTreeNode* moved = enu->search(p.y(), p.x(), -p.z(), it.getDepth());
      RC_ASSERT(moved != nullptr);
      RC_ASSERT(moved->getLogOdds() == it->getLogOdds());
      RC_ASSERT(!enu->nodeHasChildren(moved));
    }
    const auto back = tree_in_enu(*enu);
    RC_ASSERT(file_bytes(*back, false) == file_bytes(ned, false));
    RC_ASSERT(file_bytes(*back, true) == file_bytes(ned, true));
  });
}
