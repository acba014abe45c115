#include "fovx/validation/extension_ceiling.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "fovx/core/invalid_argument.hpp"

namespace fovx {
namespace {

void require_resolution(const OccupiedCells& cells, double resolution_m, const std::string& name) {
  if (cells.resolution_m != resolution_m) throw InvalidArgument(name, "must have the resolution of signals.ot_t");
}

void require_consistent(const CeilingSignals& s) {
  const double r = s.ot_t.resolution_m;
  require_resolution(s.ot_s, r, "signals.ot_s");
  require_resolution(s.camera_seen, r, "signals.camera_seen");
  require_resolution(s.camera_seen_obstacles, r, "signals.camera_seen_obstacles");
  require_resolution(s.laser_seen, r, "signals.laser_seen");
  if (s.ot_t.keys.empty()) throw InvalidArgument("signals.ot_t", "holds no occupied cell: d'_S,F as printed divides by n_T");
  if (!std::includes(s.ot_s.keys.begin(), s.ot_s.keys.end(), s.ot_t.keys.begin(), s.ot_t.keys.end())) {
    throw InvalidArgument("signals.ot_s", "does not hold every occupied cell of OT_T");
  }
}

OccupiedCells intersection_of(const OccupiedCells& a, const OccupiedCells& b) { return difference_of(a, difference_of(a, b)); }

OccupiedCells seen_plane_cells(const CeilingSignals& s) { return intersection_of(difference_of(s.ot_s, s.ot_t), s.camera_seen); }

}  // namespace

ExtensionCeiling extension_ceiling(const CeilingSignals& signals) {
  require_consistent(signals);
  ExtensionCeiling c;
  c.n_t = signals.ot_t.count();
  c.plane_beyond_ot_t = signals.ot_s.count() - c.n_t;
  c.seen_plane = seen_plane_cells(signals).count();
  c.camera_only_obstacles = difference_of(signals.camera_seen_obstacles, signals.laser_seen).count();
  c.attainable_d_s_f_printed = 1.0 + static_cast<double>(c.seen_plane) / static_cast<double>(c.n_t);
  return c;
}

double share_of_ceiling(const CeilingSignals& signals, const OccupiedCells& fused) {
  require_consistent(signals);
  require_resolution(fused, signals.ot_t.resolution_m, "fused");
  const OccupiedCells seen = seen_plane_cells(signals);
  if (seen.keys.empty()) return std::nan("");
  return static_cast<double>(intersection_of(seen, fused).count()) / static_cast<double>(seen.count());
}

}  // namespace fovx
