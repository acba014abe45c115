// Andert's rule (EQ-3.4) and the conditional free-marking automaton of approach C (EQ-3.5).
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>

#include "fovx/map/free_marking.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

namespace {

using namespace fovx;
using S = CellSymbol;

std::vector<S> symbols_of(const std::string& text) {
  std::vector<S> out;
  for (char c : text) out.push_back(c == 'F' ? S::free_or_unknown : c == 'O' ? S::occupied : S::end);
  return out;
}

std::string mask_of(const FreeMarkingOutcome& o) {
  std::string s;
  for (bool applied : o.applied) s += applied ? '1' : '0';
  return s;
}

std::string run(const std::string& symbols, int th_free, int th_occ) {
  return mask_of(conditional_free_marking(symbols_of(symbols), FreeMarkingTolerances{th_free, th_occ}));
}

// A ray: some free cells, then a random mix, then (usually) the end cell.
rc::Gen<std::string> any_ray() {
  return rc::gen::exec([] {
    std::string s(static_cast<std::size_t>(*rc::gen::inRange(0, 5)), 'F');
    const int mixed = *rc::gen::inRange(0, 12);
    for (int k = 0; k < mixed; ++k) s += *rc::gen::element('F', 'O');
    if (*rc::gen::inRange(0, 5) > 0) s += 'E';
    return s;
  });
}

}  // namespace

TEST_CASE("Andert's rule by hand: unknown takes the measurement, known only rises", "[EQ-3.4][analytic]") {
  CHECK(andert_cell_probability(std::nullopt, 0.4) == 0.4);
  CHECK(andert_cell_probability(0.3, 0.4) == 0.4);
  CHECK(andert_cell_probability(0.8, 0.4) == 0.8);
  CHECK(test::rejected_argument([] { andert_cell_probability(0.5, 1.5); }) == "measured");
  // (0, 1) with its ends excluded: a certain cell has infinite log-odds.
  CHECK(test::rejected_argument([] { andert_cell_probability(std::nullopt, 0.0); }) == "measured");
  CHECK(test::rejected_argument([] { andert_cell_probability(1.0, 0.7); }) == "current");
  const CellIndex a(1, 2, 3), b(1, 2, 4);
  const auto grid = andert_scan_updates({{{a, 1.0, 0.4}, {b, 2.0, 0.8}}, {{a, 1.5, 0.8}, {b, 1.0, 0.4}}});
  REQUIRE(grid.size() == 2);
  CHECK(grid[0].key == a);
  CHECK(grid[0].p == 0.8);
  CHECK(grid[1].p == 0.8);
}

TEST_CASE("Andert's per-scan grid holds each cell's maximum, whatever the order of the rays", "[EQ-3.4][property]") {
  rc::prop("random rays over a few cells", [] {
    const int rays = *rc::gen::inRange(1, 6);
    std::vector<std::vector<CellUpdate>> scan;
    std::map<int, double> maximum;
    for (int r = 0; r < rays; ++r) {
      std::vector<CellUpdate> ray;
      const int cells = *rc::gen::inRange(1, 6);
      for (int c = 0; c < cells; ++c) {
        const int x = *rc::gen::inRange(0, 4);
        const double p = *test::uniform(0.01, 0.99);
        ray.push_back({CellIndex(x, 0, 0), 0.0, p});
        maximum[x] = std::max(maximum.count(x) ? maximum[x] : 0.0, p);
      }
      scan.push_back(ray);
    }
    auto reversed = scan;
    std::reverse(reversed.begin(), reversed.end());
    const auto a = andert_scan_updates(scan), b = andert_scan_updates(reversed);
    RC_ASSERT(a.size() == maximum.size());
    for (const auto& u : a) RC_ASSERT(u.p == maximum[u.key.x()]);
    for (const auto& u : b) RC_ASSERT(u.p == maximum[u.key.x()]);
  });
}

TEST_CASE("the automaton by hand: grazing and staircase rays", "[EQ-3.5][analytic]") {
  // The p1 situation of Fig. 3.13: one occupied cell right before the measured cell.
  CHECK(run("FFFOE", 1, 1) == "11101");
  CHECK(run("FFFOE", 0, 0) == "11111");
  // Two occupied cells in a row exceed th_occ = 1: the run is abandoned (q4), everything applied.
  CHECK(run("FFOOE", 1, 1) == "11111");
  CHECK(run("FFOOE", 1, 2) == "11001");
  // The staircase p0: occupied, free, occupied, free before the end.
  CHECK(run("FOFOFE", 1, 1) == "100001");
  CHECK(run("FOFFOE", 1, 1) == "111111");  // two free cells exceed th_free = 1
  CHECK(run("FOFFOE", 2, 1) == "100001");
  // Without an end cell (a reading beyond Z_max) nothing is protected.
  CHECK(run("FOF", 4, 4) == "111");
  CHECK(conditional_free_marking(symbols_of("FOFE"), {1, 1}).final_state == FreeMarkingState::q3);
  CHECK(conditional_free_marking(symbols_of("FOOE"), {1, 1}).final_state == FreeMarkingState::q4);
  CHECK(conditional_free_marking(symbols_of("FF"), {1, 1}).final_state == FreeMarkingState::q0);
}

TEST_CASE("the printed Σ and δ are the guards and the alphabet: the table's rows one by one", "[ERR-3.1][analytic]") {
  const FreeMarkingTolerances t{1, 2};
  const FreeMarkingStep start;
  // σ₂ from q0 holds the first occupied cell's update (the print says "in σ₁ nicht angepasst").
  const auto first_occupied = free_marking_transition(start, S::occupied, t);
  CHECK(first_occupied.state == FreeMarkingState::q1);
  CHECK(first_occupied.j == 1);
  CHECK(first_occupied.action == FreeMarkingAction::hold);
  const auto second = free_marking_transition(first_occupied, S::occupied, t);
  CHECK(second.state == FreeMarkingState::q1);
  CHECK(second.j == 2);
  CHECK(free_marking_transition(second, S::occupied, t).action == FreeMarkingAction::flush_then_apply);
  const auto gap = free_marking_transition(first_occupied, S::free_or_unknown, t);
  CHECK(gap.state == FreeMarkingState::q2);
  CHECK(gap.i == 1);
  CHECK(free_marking_transition(gap, S::free_or_unknown, t).state == FreeMarkingState::q4);
  const auto again = free_marking_transition(gap, S::occupied, t);
  CHECK(again.state == FreeMarkingState::q1);
  CHECK(again.j == 1);
  CHECK(free_marking_transition(gap, S::end, t).action == FreeMarkingAction::drop_then_apply);
  CHECK(test::rejected_argument([&] { free_marking_transition(start, S::end, FreeMarkingTolerances{-1, 0}); }) == "th_free");
  const auto ended = free_marking_transition(start, S::end, t);
  CHECK(test::rejected_argument([&] { free_marking_transition(ended, S::free_or_unknown, t); }) == "symbol");
  CHECK(test::rejected_argument([] { conditional_free_marking(symbols_of("FEF"), {1, 1}); }) == "symbols");
}

TEST_CASE("approach C's presets are Table 3.1's, not the text's description of C(2) and C(3)", "[ERR-3.2][analytic]") {
  CHECK(approach_c_preset(1).th_free == 1);
  CHECK(approach_c_preset(1).th_occ == 1);
  CHECK(approach_c_preset(2).th_free == 4);
  CHECK(approach_c_preset(2).th_occ == 1);
  CHECK(approach_c_preset(3).th_free == 1);
  CHECK(approach_c_preset(3).th_occ == 4);
  CHECK(approach_c_preset(4).th_free == 2);
  CHECK(approach_c_preset(4).th_occ == 8);
  CHECK(test::rejected_argument([] { approach_c_preset(5); }) == "set");
}

// Plain at zero tolerances, free before the first occupied cell, the end cell applied, all or a
// protected stretch, and monotone in the tolerances.
TEST_CASE("the automaton's outcome follows from its table for any ray and tolerances", "[EQ-3.5][property]") {
  rc::prop("random rays and tolerances", [] {
    const std::string ray = *any_ray();
    const int th_free = *rc::gen::inRange(0, 5), th_occ = *rc::gen::inRange(0, 5);
    const std::string mask = run(ray, th_free, th_occ);
    RC_ASSERT(run(ray, 0, 0) == std::string(ray.size(), '1'));
    const auto first_occupied = ray.find('O');
    for (std::size_t k = 0; k < std::min(first_occupied, ray.size()); ++k) RC_ASSERT(mask[k] == '1');
    if (!ray.empty() && ray.back() == 'E') RC_ASSERT(mask.back() == '1');
    // Either everything is applied, or everything but the cells from the first occupied one to the end.
    if (mask != std::string(ray.size(), '1')) {
      RC_ASSERT(ray.back() == 'E');
      for (std::size_t k = 0; k < ray.size(); ++k) {
        RC_ASSERT(mask[k] == (k < first_occupied || k + 1 == ray.size() ? '1' : '0'));
      }
    }
    const std::string looser = run(ray, th_free + *rc::gen::inRange(0, 3), th_occ + *rc::gen::inRange(0, 3));
    for (std::size_t k = 0; k < ray.size(); ++k) RC_ASSERT(!(mask[k] == '0' && looser[k] == '1'));
  });
}
