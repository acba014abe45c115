// spec: EQ-2.54 … EQ-2.63, EQ-3.6, ALG-octomap-key, ALG-ray-traversal, ERR-2.22
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>

#include <octomap/OcTree.h>

#include "fovx/map/grid_index.hpp"
#include "fovx/map/occupancy.hpp"
#include "fovx/map/ray_traversal.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;
using fovx::test::rejected_argument;
using fovx::test::rejection_message;
using fovx::test::uniform;

namespace {

// A point at least 1 % of a cell away from every cell border, rounded to float: OctoMap keeps points as
// floats, and a point on a border (or a ray through an edge) has two equally right answers.
rc::Gen<Vec3> point_inside_a_cell(double resolution_m, int max_cells) {
  const auto coordinate = rc::gen::apply(
      [resolution_m](int cell, double fraction) { return static_cast<double>(static_cast<float>((cell + fraction) * resolution_m)); },
      rc::gen::inRange(-max_cells, max_cells), fovx::test::uniform(0.01, 0.99));
  return rc::gen::apply([](double x, double y, double z) { return Vec3(x, y, z); }, coordinate, coordinate, coordinate);
}

octomap::point3d as_float(const Vec3& p) {
  return octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
}

CellIndex key_of(const octomap::OcTreeKey& k) { return CellIndex(k[0], k[1], k[2]); }

}  // namespace

TEST_CASE("cell index and centre by hand", "[EQ-2.54][EQ-2.55][analytic]") {
  const Vec3 t(1.0, 0.0, -0.5);
  CHECK(cell_index(Vec3(1.0, 0.0, -0.5), t, 0.5) == CellIndex(0, 0, 0));
  CHECK(cell_index(Vec3(1.24, 0.26, -0.5), t, 0.5) == CellIndex(0, 1, 0));  // centres at multiples of 0.5
  CHECK(cell_index(Vec3(0.74, -0.26, -1.0), t, 0.5) == CellIndex(-1, -1, -1));
  CHECK(cell_centre(CellIndex(2, -1, 3), t, 0.5) == Vec3(2.0, -0.5, 1.0));
  CHECK(rejected_argument([] { cell_index(Vec3::Zero(), Vec3::Zero(), 0.0); }) == "d_m");
}

TEST_CASE("a point lies within half a cell of its cell's centre", "[EQ-2.54][EQ-2.55][property]") {
  rc::prop("|p − centre(index(p))| ≤ d/2 per axis; index(centre(k)) = k", [] {
    const Vec3 p = *fovx::test::vec3_in(-500, 500), t = *fovx::test::vec3_in(-5, 5);
    const double d = *uniform(0.01, 2.0);
    const CellIndex k = cell_index(p, t, d);
    RC_ASSERT(((p - cell_centre(k, t, d)).cwiseAbs().array() <= 0.5 * d * (1 + 1e-9)).all());
    RC_ASSERT(cell_index(cell_centre(k, t, d), t, d) == k);
  });
}

TEST_CASE("OctoMap keys by hand: eq. 2.54 shifted by half a cell", "[ALG-octomap-key][analytic]") {
  CHECK(octomap_key(Vec3(0.0, 0.05, -0.05), 0.1) == CellIndex(32768, 32768, 32767));
  CHECK(octomap_key(Vec3(0.1, 0.0, 0.0), 0.1) == CellIndex(32769, 32768, 32768));
  CHECK(rejected_argument([] { octomap_key(Vec3(4000, 0, 0), 0.1); }) == "p");
}

TEST_CASE("our OctoMap keys equal OcTree::coordToKey and eq. 2.54 with t = res/2", "[ALG-octomap-key][EQ-2.54][property]") {
  rc::prop("octomap_key(p) = OcTree::coordToKey(p) per axis ≈ cell_index(p, (res/2)·1, res) + 2¹⁵", [] {
    const double res = *rc::gen::element(0.05, 0.1, 0.2, 0.5);
    const octomap::OcTree tree(res);
    const Vec3 p = *fovx::test::vec3_in(-1000, 1000);
    const CellIndex ours = octomap_key(p, res);
    RC_ASSERT(ours == CellIndex(tree.coordToKey(p.x()), tree.coordToKey(p.y()), tree.coordToKey(p.z())));
    const CellIndex shifted = cell_index(p, Vec3::Constant(0.5 * res), res) + CellIndex::Constant(1 << 15);
    // Equal per axis; only within rounding of a cell border may 1/res and ÷res put p on either side
    // (a ±1 allowance everywhere would let a cell index off by one pass).
    int axes_at_border = 0;
    for (int a = 0; a < 3; ++a) {
      const double cells = p(a) / res;
      const bool at_border = std::abs(cells - std::round(cells)) <= 1e-9 * std::max(1.0, std::abs(cells));
      axes_at_border += at_border ? 1 : 0;
      RC_ASSERT(std::abs(ours(a) - shifted(a)) <= (at_border ? 1 : 0));
    }
    RC_CLASSIFY(axes_at_border > 0, "some axis within rounding of a border");
  });
  rc::prop("on the borders themselves, p = k·res and one ulp either side", [] {
    const double res = *rc::gen::element(0.05, 0.1, 0.2, 0.5);
    const int k = *rc::gen::inRange(-30000, 30000);
    const double border = k * res;
    const double p = *rc::gen::element(border, std::nextafter(border, -1e9), std::nextafter(border, 1e9));
    const int ours = octomap_key(Vec3(p, 0.0, 0.0), res).x();
    RC_ASSERT(ours == static_cast<int>(octomap::OcTree(res).coordToKey(p)));
    const int shifted = cell_index(Vec3(p, 0.0, 0.0), Vec3::Constant(0.5 * res), res).x() + (1 << 15);
    RC_ASSERT(std::abs(ours - shifted) <= 1);
    // The cell is the one on p's side of the border, or the border's own (k) when p is on it.
    RC_ASSERT(ours - (1 << 15) == k || ours - (1 << 15) == k - 1);
  });
}

TEST_CASE("a ray along an axis by hand", "[ALG-ray-traversal][analytic]") {
  const RayCells ray = ray_cells(Vec3(0.05, 0.05, 0.05), Vec3(0.35, 0.05, 0.05), 0.1);
  REQUIRE(ray.traversed.size() == 3);
  CHECK(ray.traversed[0] == CellIndex(32768, 32768, 32768));
  CHECK(ray.traversed[2] == CellIndex(32770, 32768, 32768));
  CHECK(ray.end == CellIndex(32771, 32768, 32768));
  CHECK(ray_cells(Vec3(0.01, 0.01, 0.01), Vec3(0.02, 0.03, 0.04), 0.1).traversed.empty());
  CHECK(rejected_argument([] { ray_cells(Vec3::Zero(), Vec3(1e6, 0, 0), 0.1); }) == "end");
}

TEST_CASE("ray traversal equals OcTree::computeRayKeys and walks through face neighbours", "[ALG-ray-traversal][property]") {
  rc::prop("same cells in the same order as OctoMap; consecutive cells share a face; each is hit by the segment", [] {
    const double res = *rc::gen::element(0.05, 0.1, 0.25);
    const octomap::OcTree tree(res);
    const Vec3 origin = *point_inside_a_cell(res, 100), end = *point_inside_a_cell(res, 100);
    octomap::KeyRay oracle;
    RC_ASSERT(tree.computeRayKeys(as_float(origin), as_float(end), oracle));
    const RayCells ours = ray_cells(origin, end, res);
    RC_ASSERT(ours.traversed.size() == oracle.size());
    std::size_t i = 0;
    for (const octomap::OcTreeKey& k : oracle) RC_ASSERT(ours.traversed[i++] == key_of(k));
    for (std::size_t j = 1; j < ours.traversed.size(); ++j) {
      RC_ASSERT((ours.traversed[j] - ours.traversed[j - 1]).cwiseAbs().sum() == 1);
    }
    for (const CellIndex& c : ours.traversed) {
      // Slab test: the segment meets the cell box.
      const Vec3 lo = (c.cast<double>() - Vec3::Constant(1 << 15)) * res, hi = lo + Vec3::Constant(res);
      double t0 = 0.0, t1 = 1.0;
      for (int a = 0; a < 3; ++a) {
        const double d = end(a) - origin(a);
        if (std::abs(d) < 1e-15) continue;
        // Grown by 10 µm: OctoMap's float arithmetic may pass a cell edge by a float's rounding.
        double ta = (lo(a) - 1e-5 - origin(a)) / d, tb = (hi(a) + 1e-5 - origin(a)) / d;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
      }
      RC_ASSERT(t0 <= t1);
    }
  });
}

TEST_CASE("cell states, log-odds and the decision by hand", "[EQ-2.56][EQ-2.57][EQ-2.58][EQ-2.59][analytic]") {
  CHECK(require_binary_state(1) == 1);
  CHECK(rejected_argument([] { require_binary_state(2); }) == "o_m");
  CHECK(rejected_argument([] { require_occupancy_probability(1.5); }) == "p_m");
  CHECK(log_odds(0.5) == 0.0);
  CHECK(log_odds(0.8) == Approx(std::log(4.0)).epsilon(1e-15));
  CHECK(probability_from_log_odds(std::log(4.0)) == Approx(0.8).epsilon(1e-15));
  CHECK(rejected_argument([] { log_odds(1.0); }) == "p_m");
  CHECK(occupancy_decision(0.5) == 0);
  CHECK(occupancy_decision(0.51) == 1);
  CHECK(occupancy_decision(0.6, 0.7) == 0);
}

TEST_CASE("log-odds invert, decide like the probability, and the states keep their domains",
          "[EQ-2.56][EQ-2.57][EQ-2.58][EQ-2.59][property]") {
  rc::prop("p(l(p)) = p; l > l_unknown ⇔ p > p_unknown; states outside their domains are rejected", [] {
    const double p = *uniform(1e-6, 1 - 1e-6), p_unknown = *uniform(0.05, 0.95);
    RC_ASSERT(std::abs(probability_from_log_odds(log_odds(p)) - p) < 1e-12);
    RC_ASSERT(occupancy_decision(p, p_unknown) == (log_odds(p) > log_odds(p_unknown) ? 1 : 0));
    RC_ASSERT(require_occupancy_probability(p) == p);
    RC_ASSERT(rejected_argument([&] { require_occupancy_probability(1 + p); }) == "p_m");
    const int o = *rc::gen::inRange(-5, 6);
    RC_ASSERT(rejected_argument([&] { require_binary_state(o); }) == (o == 0 || o == 1 ? "(nothing rejected)" : "o_m"));
  });
}

TEST_CASE("Bayes update by hand", "[EQ-2.60][EQ-2.61][analytic]") {
  // Odds 1 (prior 0.5): two hits of 0.8 give odds 16, p = 16/17.
  CHECK(bayes_update_probability(0.8, 0.8, 0.5) == Approx(16.0 / 17.0).epsilon(1e-15));
  CHECK(bayes_update_log_odds(std::log(4.0), std::log(4.0), 0.0) == Approx(std::log(16.0)).epsilon(1e-15));
  // A measurement equal to the prior changes nothing.
  CHECK(bayes_update_probability(0.3, 0.6, 0.6) == Approx(0.3).epsilon(1e-14));
}

TEST_CASE("the Bayes update gives a probability where its odds leave the doubles", "[EQ-2.60][bad-input]") {
  // Prior 5e-324: odds (7/3)/5e-324 ≈ 4.7e323 exceed DBL_MAX, so p = 1 − 1/(1 + odds) rounds to 1
  // (it was 'a non-finite p').
  CHECK(bayes_update_probability(0.5, 0.7, 5e-324) == 1.0);
  // Odds 1e-200 · 1e-200 / 1e-300 = 1e-100 (the factors 1/(1 − p) differ from 1 by 1e-200), so p = 1e-100;
  // the product 1e-400 underflows to 0 in the odds form (it was 0). The log-odds sum, about −230, carries
  // an absolute error of a few 1e-13 from three logarithms of magnitude up to 691: hence 1e-12 relative.
  CHECK(bayes_update_probability(1e-200, 1e-200, 1e-300) == Approx(1e-100).epsilon(1e-12));
  // A subnormal previous probability with a neutral measurement and prior stays itself.
  CHECK(bayes_update_probability(5e-324, 0.5, 0.5) == 5e-324);
}

TEST_CASE("the odds and log-odds forms of the Bayes update agree, and the update is order-free", "[EQ-2.60][EQ-2.61][property]") {
  rc::prop("l(update_p(a, b, c)) = update_l(l(a), l(b), l(c)); updating with b then d equals d then b", [] {
    const double a = *uniform(0.01, 0.99), b = *uniform(0.01, 0.99), c = *uniform(0.01, 0.99), d = *uniform(0.01, 0.99);
    const double via_probability = log_odds(bayes_update_probability(a, b, c));
    RC_ASSERT(std::abs(via_probability - bayes_update_log_odds(log_odds(a), log_odds(b), log_odds(c))) < 1e-9);
    const double bd = bayes_update_probability(bayes_update_probability(a, b, c), d, c);
    const double db = bayes_update_probability(bayes_update_probability(a, d, c), b, c);
    RC_ASSERT(std::abs(bd - db) < 1e-12);
  });
}

TEST_CASE("parent aggregation by hand, and the mean of log-odds versus OctoMap's mean of probabilities",
          "[EQ-2.62][EQ-2.63][ERR-2.22][analytic]") {
  const ChildLogOdds children{3.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, -2.0};  // inside OctoMap's clamping range
  CHECK(parent_log_odds_mean(children) == 0.25);
  CHECK(parent_log_odds_max(children) == 3.0);
  // The eight leaves of one parent in an OcTree: keys 32768 and 32769 per axis.
  octomap::OcTree tree(0.1);
  int i = 0;
  for (float z : {0.05f, 0.15f}) {
    for (float y : {0.05f, 0.15f}) {
      for (float x : {0.05f, 0.15f})
        tree.setNodeValue(octomap::point3d(x, y, z), static_cast<float>(children[static_cast<std::size_t>(i++)]));
    }
  }
  const octomap::OcTreeNode* parent = tree.search(octomap::point3d(0.1f, 0.1f, 0.1f), 15);
  REQUIRE(parent != nullptr);
  CHECK(parent->getLogOdds() == Approx(parent_log_odds_max(children)).epsilon(1e-6));  // OctoMap keeps the max
  // OctoMap's mean averages probabilities: logit((σ(3) + σ(1) + 5·0.5 + σ(−2))/8) = 0.1516, not 0.25.
  CHECK(parent->getMeanChildLogOdds() == Approx(0.1516).margin(1e-3));
  CHECK(std::abs(parent->getMeanChildLogOdds() - parent_log_odds_mean(children)) > 0.05);
}

TEST_CASE("the mean lies between the extremes and the max is conservative", "[EQ-2.62][EQ-2.63][property]") {
  rc::prop("min ≤ mean ≤ max; max ≥ every child; both are the child's value when all agree", [] {
    ChildLogOdds c;
    for (double& l : c) l = *uniform(-10, 10);
    const double mean = parent_log_odds_mean(c), max = parent_log_odds_max(c);
    RC_ASSERT(mean <= max + 1e-12);
    RC_ASSERT(mean >= *std::min_element(c.begin(), c.end()) - 1e-12);
    for (double l : c) RC_ASSERT(max >= l);
    ChildLogOdds same;
    same.fill(c[0]);
    RC_ASSERT(std::abs(parent_log_odds_mean(same) - c[0]) < 1e-12);
    RC_ASSERT(parent_log_odds_max(same) == c[0]);
  });
}

TEST_CASE("the node counts printed in §3.2.5", "[EQ-3.6][analytic]") {
  CHECK(complete_tree_node_count(10) == 1227133513ull);
  CHECK(complete_tree_node_count(12) == 78536544841ull);
  CHECK(complete_tree_node_count(0) == 1);
  CHECK(rejected_argument([] { complete_tree_node_count(40); }) == "height");
}

TEST_CASE("the node count's 2^62 limit holds at its end for another N, and the message names N", "[EQ-3.6][bad-input]") {
  // 49^11 = 7^22 ≤ 2^62 < 50^11 (Python's integers): h = 10 allows N = 49 and no more; a too large N
  // makes the height too large for it, so the message gives N's value beside the height it names.
  CHECK(complete_tree_node_count(10, 49) == 81454605178812251ull);
  CHECK(rejected_argument([] { complete_tree_node_count(10, 50); }) == "height");
  CHECK_THAT(rejection_message([] { complete_tree_node_count(10, 50); }), Catch::Matchers::Contains("children_per_node = 50"));
}

TEST_CASE("a complete tree has one root plus N times the nodes of a tree one level lower", "[EQ-3.6][property]") {
  rc::prop("n(h) = 1 + N·n(h − 1); leaves N^h", [] {
    const int n = *rc::gen::inRange(2, 9), h = *rc::gen::inRange(1, 12);
    RC_ASSERT(complete_tree_node_count(h, n) == 1 + static_cast<std::uint64_t>(n) * complete_tree_node_count(h - 1, n));
  });
}

TEST_CASE("a cell size so small that every point lies too far is named in the message", "[ALG-octomap-key][EQ-2.54][bad-input]") {
  // 1 m over a subnormal cell size is beyond every int: the point is rejected, and the reason names
  // what made it too far (before: "lies too far from the grid origin").
  CHECK_THAT(fovx::test::rejection_message([] { octomap_key(Vec3(1.0, 0, 0), 5e-324); }), Catch::Contains("resolution_m"));
  CHECK_THAT(fovx::test::rejection_message([] { cell_index(Vec3(1.0, 0, 0), Vec3::Zero(), 5e-324); }), Catch::Contains("d_m"));
  CHECK_THAT(fovx::test::rejection_message([] { cell_index(Vec3::Zero(), Vec3(1e308, 0, 0), 0.5); }), Catch::Contains("t_mi"));
}
