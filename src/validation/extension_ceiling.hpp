#pragma once
// spec: ALG-extension-ceiling (spec/4.6-validation.md) — beyond the print: how far the field-of-view
// extension could reach on a scene. The plane cells OT_S adds to OT_T that the camera ever sees are all
// a fused map can gain on the plane; a perfect one holds OT_T and them and no false alarm.

#include "fovx/validation/occupied_cells.hpp"

namespace fovx {

/// The cell sets the ceiling is made of, all at one resolution.
struct CeilingSignals {
  OccupiedCells ot_t;                   ///< the laser-only map of every scan
  OccupiedCells ot_s;                   ///< OT_T and the ground plane's cells (must hold OT_T)
  OccupiedCells camera_seen;            ///< the cells of the true surface points the camera saw
  OccupiedCells camera_seen_obstacles;  ///< those of them off the ground
  OccupiedCells laser_seen;             ///< the cells of the true points of the laser's beams
};

struct ExtensionCeiling {
  long long n_t = 0;                      ///< OT_T's occupied cells
  long long plane_beyond_ot_t = 0;        ///< OT_S's cells that OT_T does not hold
  long long seen_plane = 0;               ///< those the camera saw: the most n_Pl can reach
  long long camera_only_obstacles = 0;    ///< obstacle cells the camera saw and no laser beam met
  double attainable_d_s_f_printed = 0.0;  ///< d'_S,F as printed of OT_T ∪ seen plane cells: 1 + seen_plane/n_T
};

/// The ceiling of a scene. OT_S must hold OT_T (an InvalidArgument naming signals.ot_s) and OT_T must not
/// be empty (naming signals.ot_t: d'_S,F as printed divides by n_T); every set at ot_t's resolution
/// (naming the one that is not).
/// spec: ALG-extension-ceiling
ExtensionCeiling extension_ceiling(const CeilingSignals& signals);

/// The share of the attainable plane cells a fused map holds occupied, in [0, 1]; NaN when the camera saw
/// none. fused must be at the signals' resolution (naming fused).
/// spec: ALG-extension-ceiling
double share_of_ceiling(const CeilingSignals& signals, const OccupiedCells& fused);

}  // namespace fovx
