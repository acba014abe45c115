// The limits on a mapping run's work and tree (without them `map --resolution 0.001` runs for hours and
// ends in bad_alloc or the kernel's OOM killer): the bound before a run, counted by hand, and the
// resolution its refusal proposes, which must pass; the tree's size while the run goes on.
#include <octomap/OcTree.h>
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <regex>
#include <string>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/map/mapping_work.hpp"

namespace {

using namespace fovx;

std::string refusal_of(const MappingWork& work) {
  try {
    require_mapping_work_bounded(work);
  } catch (const InvalidArgument& e) {
    CHECK(e.argument() == "resolution");
    return e.reason();
  }
  return "";
}

}  // namespace

TEST_CASE("a run's cell steps are bounded by scans, beams and the longest ray in cells", "[map][limits][analytic]") {
  // 2 scans × 3 beams × 30 m / 0.5 m = 360.
  CHECK(ray_cell_steps_bound(MappingWork{2, 3, 30.0, 0.5, 0}) == 360.0);
  // A ray of 1 m at 0.3 m crosses at most ⌈3.33⌉ = 4 cells: 1 × 1 × 4.
  CHECK(ray_cell_steps_bound(MappingWork{1, 1, 1.0, 0.3, 0}) == 4.0);
  // A inserts two levels finer: 0.125 m cells, 240 a ray.
  CHECK(ray_cell_steps_bound(MappingWork{2, 3, 30.0, 0.5, 2}) == 1440.0);
  // The meadow as flown (646 scans of 1081 beams, 30 m): at the printed 0.5 m 4.2·10⁷ steps pass; at 1 mm
  // 2.1·10¹⁰ do not.
  CHECK_NOTHROW(require_mapping_work_bounded(MappingWork{646, 1081, 30.0, 0.5, 0}));
  const std::string refusal = refusal_of(MappingWork{646, 1081, 30.0, 0.001, 0});
  CHECK_THAT(refusal, Catch::Contains("of 0.001 m makes 646 scans of 1081 beams up to 30 m long cross up to 2.09e+10 cells") &&
                          Catch::Contains("take 0.00699 m or coarser"));
  // The limit itself passes: 5·10⁷ beams at 30 m and 0.5 m are 3·10⁹ steps.
  CHECK(kMaxRayCellSteps == 3e9);
  CHECK_NOTHROW(require_mapping_work_bounded(MappingWork{50000, 1000, 30.0, 0.5, 0}));
  CHECK_FALSE(refusal_of(MappingWork{50001, 1000, 30.0, 0.5, 0}).empty());
}

TEST_CASE("the resolution a refusal proposes is one the bound passes", "[map][limits][property]") {
  rc::prop("the proposed resolution passes, unless the beams alone exceed the limit", [] {
    const MappingWork work{*rc::gen::inRange<long long>(1, 100000), *rc::gen::inRange(1, 100001), *rc::gen::inRange(1, 2000) / 10.0,
                           std::ldexp(1.0, -*rc::gen::inRange(0, 30)), *rc::gen::inRange(0, 4)};
    const std::string refusal = refusal_of(work);
    RC_PRE(!refusal.empty());
    // With more beams than steps, no resolution passes: only fewer scans do.
    const bool beams_alone_exceed = static_cast<double>(work.scans) * work.beams_per_scan > kMaxRayCellSteps;
    RC_CLASSIFY(beams_alone_exceed);
    RC_ASSERT(beams_alone_exceed == (refusal.find("take ") == std::string::npos));
    RC_PRE(!beams_alone_exceed);
    std::smatch m;
    RC_ASSERT(std::regex_search(refusal, m, std::regex("take ([0-9.e+-]+) m or coarser")));
    MappingWork proposed = work;
    proposed.resolution_m = std::stod(m[1].str());
    RC_ASSERT(ray_cell_steps_bound(proposed) <= kMaxRayCellSteps);
  });
}

TEST_CASE("a tree that grows past its node limit is refused naming the resolution", "[map][limits][analytic]") {
  octomap::OcTree tree(0.5);
  tree.updateNode(octomap::point3d(0.1f, 0.1f, 0.1f), true);
  // One leaf at depth 16: the root, 15 inner nodes and the leaf are 17 nodes.
  REQUIRE(tree.size() == 17);
  CHECK_NOTHROW(require_tree_within_limit(tree.size(), TreeLimit{0.5, 1, 17}));
  try {
    require_tree_within_limit(tree.size(), TreeLimit{0.5, 3, 16});
    FAIL("a tree of 17 nodes passed a limit of 16");
  } catch (const InvalidArgument& e) {
    CHECK(e.argument() == "resolution");
    CHECK_THAT(e.reason(), Catch::Contains("of 0.5 m made the map's tree grow past 16 nodes within 3 scans"));
  }
}
