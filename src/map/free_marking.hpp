#pragma once
// spec: EQ-3.4, EQ-3.5 (spec/3.2-free-marking.md) — the per-cell rules of §3.2 against unintended
// free-marking: Andert's rising-only grid and the conditional free-marking automaton of approach C.

#include <map>
#include <optional>
#include <string_view>
#include <vector>

#include "fovx/map/ray_update.hpp"

namespace fovx {

/// Andert's rule: an unknown cell takes the measured probability, a known one only when it rises.
/// spec: EQ-3.4
double andert_cell_probability(std::optional<double> current, double measured);

/// EQ-3.4's grid M_t of one data set, filled ray by ray: one update per cell, the largest p any ray gave
/// it, in the order the cells first appear. A data set's rays need not be held together.
/// spec: EQ-3.4
class AndertGrid {
public:
  void add(const std::vector<CellUpdate>& ray);
  const std::vector<CellUpdate>& updates() const { return grid_; }

private:
  struct KeyLess {
    bool operator()(const CellIndex& a, const CellIndex& b) const;
  };
  std::vector<CellUpdate> grid_;
  std::map<CellIndex, std::size_t, KeyLess> slot_;
};

/// One scan's per-ray updates folded into one update per cell by EQ-3.4 (first-appearance order).
/// spec: EQ-3.4
std::vector<CellUpdate> andert_scan_updates(const std::vector<std::vector<CellUpdate>>& rays);

/// A cell along the ray as the automaton reads it (its state before the measurement).
enum class CellSymbol { free_or_unknown, occupied, end };

enum class FreeMarkingState { q0, q1, q2, q3, q4 };

/// The tolerances of approach C, ≥ 0.
struct FreeMarkingTolerances {
  int th_free = 0;
  int th_occ = 0;
};

/// What the automaton does with the current cell's update.
enum class FreeMarkingAction {
  apply,             ///< apply it now
  hold,              ///< buffer it
  flush_then_apply,  ///< apply the buffer, then it (the conditional free-marking is abandoned: q4)
  drop_then_apply,   ///< drop the buffer, apply it (the end cell: q3)
};

struct FreeMarkingStep {
  FreeMarkingState state = FreeMarkingState::q0;
  int i = 0;  ///< ordinal of the current free cell in a free run after an occupied cell
  int j = 0;  ///< ordinal of the current occupied cell in a run of occupied cells
  FreeMarkingAction action = FreeMarkingAction::apply;
};

/// One row of the transition table of spec EQ-3.5. Negative tolerances are rejected (InvalidArgument
/// naming th_free or th_occ); an input after a final state q3 is rejected (naming symbol).
/// spec: EQ-3.5
FreeMarkingStep free_marking_transition(const FreeMarkingStep& from, CellSymbol symbol, const FreeMarkingTolerances& tolerances);

struct FreeMarkingOutcome {
  std::vector<bool> applied;  ///< per cell of the ray, in order: is its update applied?
  FreeMarkingState final_state = FreeMarkingState::q0;
};

/// The automaton over one ray's cells, sensor cell first; the end cell (if any) must be last. Whatever
/// is still held when a ray ends without an end cell (a reading beyond Z_max) is applied.
/// spec: EQ-3.5
FreeMarkingOutcome conditional_free_marking(const std::vector<CellSymbol>& symbols, const FreeMarkingTolerances& tolerances);

/// "q0" … "q4".
std::string_view state_name(FreeMarkingState state);

/// Table 3.1's parameter sets of approach C: C(1) = (1, 1), C(2) = (4, 1), C(3) = (1, 4), C(4) = (2, 8)
/// as (th_free, th_occ); set ∈ [1, 4] (ERR-3.2).
FreeMarkingTolerances approach_c_preset(int set);

}  // namespace fovx
