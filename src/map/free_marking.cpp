#include "fovx/map/free_marking.hpp"

#include <algorithm>
#include <string>
#include <tuple>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {
namespace {

using State = FreeMarkingState;
using Action = FreeMarkingAction;

FreeMarkingStep step(State state, int i, int j, Action action) { return FreeMarkingStep{state, i, j, action}; }

// Leaving q1 or q2 towards q4: the held updates are applied first.
FreeMarkingStep abandon() { return step(State::q4, 0, 0, Action::flush_then_apply); }

}  // namespace

double andert_cell_probability(std::optional<double> current, double measured) {
  require_in_open_range(measured, 0.0, 1.0, "measured");
  if (!current) return measured;
  require_in_open_range(*current, 0.0, 1.0, "current");
  return std::max(*current, measured);
}

bool AndertGrid::KeyLess::operator()(const CellIndex& a, const CellIndex& b) const {
  return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
}

void AndertGrid::add(const std::vector<CellUpdate>& ray) {
  for (const CellUpdate& u : ray) {
    const auto [at, inserted] = slot_.emplace(u.key, grid_.size());
    if (inserted) {
      grid_.push_back(CellUpdate{u.key, u.z_m, andert_cell_probability(std::nullopt, u.p)});
    } else if (andert_cell_probability(grid_[at->second].p, u.p) > grid_[at->second].p) {
      grid_[at->second] = CellUpdate{u.key, u.z_m, u.p};
    }
  }
}

std::vector<CellUpdate> andert_scan_updates(const std::vector<std::vector<CellUpdate>>& rays) {
  AndertGrid grid;
  for (const auto& ray : rays) grid.add(ray);
  return grid.updates();
}

FreeMarkingStep free_marking_transition(const FreeMarkingStep& from, CellSymbol symbol, const FreeMarkingTolerances& t) {
  if (t.th_free < 0) throw InvalidArgument("th_free", "must be ≥ 0, got " + std::to_string(t.th_free));
  if (t.th_occ < 0) throw InvalidArgument("th_occ", "must be ≥ 0, got " + std::to_string(t.th_occ));
  const bool end = symbol == CellSymbol::end, occupied = symbol == CellSymbol::occupied;
  switch (from.state) {
    case State::q0:
      if (end) return step(State::q3, 0, 0, Action::apply);
      if (!occupied) return step(State::q0, 0, 0, Action::apply);
      return 1 <= t.th_occ ? step(State::q1, 0, 1, Action::hold) : step(State::q4, 0, 0, Action::apply);
    case State::q1:
      if (end) return step(State::q3, 0, 0, Action::drop_then_apply);
      if (occupied) return from.j + 1 <= t.th_occ ? step(State::q1, 0, from.j + 1, Action::hold) : abandon();
      return 1 <= t.th_free ? step(State::q2, 1, from.j, Action::hold) : abandon();
    case State::q2:
      if (end) return step(State::q3, 0, 0, Action::drop_then_apply);
      if (occupied) return step(State::q1, 0, 1, Action::hold);
      return from.i + 1 <= t.th_free ? step(State::q2, from.i + 1, from.j, Action::hold) : abandon();
    case State::q3: throw InvalidArgument("symbol", "the ray has already ended in its end cell (q3)");
    case State::q4: return step(State::q4, 0, 0, Action::apply);
  }
  return from;
}

FreeMarkingOutcome conditional_free_marking(const std::vector<CellSymbol>& symbols, const FreeMarkingTolerances& t) {
  FreeMarkingOutcome out;
  out.applied.assign(symbols.size(), false);
  std::vector<std::size_t> held;
  FreeMarkingStep current;
  for (std::size_t k = 0; k < symbols.size(); ++k) {
    if (symbols[k] == CellSymbol::end && k + 1 != symbols.size()) {
      throw InvalidArgument("symbols", "the end cell must be the last cell of the ray");
    }
    current = free_marking_transition(current, symbols[k], t);
    switch (current.action) {
      case Action::hold: held.push_back(k); break;
      case Action::flush_then_apply:
        for (std::size_t h : held) out.applied[h] = true;
        held.clear();
        out.applied[k] = true;
        break;
      case Action::drop_then_apply:
        held.clear();
        out.applied[k] = true;
        break;
      case Action::apply: out.applied[k] = true; break;
    }
  }
  for (std::size_t h : held) out.applied[h] = true;  // no end cell: nothing to protect
  out.final_state = current.state;
  return out;
}

std::string_view state_name(FreeMarkingState state) {
  static constexpr std::string_view names[] = {"q0", "q1", "q2", "q3", "q4"};
  return names[static_cast<int>(state)];
}

FreeMarkingTolerances approach_c_preset(int set) {
  static constexpr FreeMarkingTolerances table[] = {{1, 1}, {4, 1}, {1, 4}, {2, 8}};
  if (set < 1 || set > 4) throw InvalidArgument("set", "approach C has the parameter sets 1 to 4 (Table 3.1)");
  return table[set - 1];
}

}  // namespace fovx
