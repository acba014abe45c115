#pragma once
// spec: ALG-detection-curves (spec/4.6-validation.md) — Figs. 4.36–4.38: Table 4.3 after every scan, of the
// laser-only map OT_L,1:i and the fused map OT_F,1:i against the signals OT_T, OT_S and OT_G.

#include <optional>
#include <vector>

#include "fovx/validation/occupied_cells.hpp"

namespace fovx {

/// The occupied cells of both maps after one scan.
struct IncrementCells {
  int scan = 0;
  double t_s = 0.0;     ///< since the first scan began
  OccupiedCells laser;  ///< OT_L,1:i
  OccupiedCells fused;  ///< OT_F,1:i
};

/// The signals, known after the flight.
struct ValidationSignals {
  OccupiedCells ot_t;                 ///< the laser-only map of every scan
  OccupiedCells ot_s;                 ///< OT_T and the ground plane's cells (ALG-validation-trees)
  std::optional<OccupiedCells> ot_g;  ///< the true surfaces the sensors saw, where there is a truth
};

struct DetectionRow {
  int scan = 0;
  double t_s = 0.0;
  ContingencyTable t_l;                      ///< OT_L,1:i against OT_T (Fig. 4.36, d'_T,L)
  ContingencyTable t_f;                      ///< OT_F,1:i against OT_T (d'_T,F)
  ContingencyTable s_f;                      ///< OT_F,1:i against OT_S (Fig. 4.37, d'_S,F): its hits are n_Hi + n_Pl
  std::optional<ContingencyTable> g_l, g_f;  ///< both maps against OT_G
  /// n_Pl: hits on the plane's cells, OT_S's cells that OT_T does not hold (OT_S ⊇ OT_T).
  long long n_pl() const { return s_f.n_hi - t_f.n_hi; }
};

/// d'_S,F as printed (ERR-4.21): eq. 4.16's form with the hits n_Hi + n_Pl against OT_S and the print's
/// n_Tr, the occupied cells of OT_T: (n_Hi + n_Pl)/n_T − n_Fa/(n − n_T). No rate: it exceeds 1 once the
/// fused map holds more of the plane than the laser has obstacles; eq. 4.16 of row.s_f is the rate.
/// spec: ALG-detection-curves
double printed_d_prime_s_f(const DetectionRow& row);

/// One row per increment, every table over n = 8^tree_height cells (as printed, ERR-4.14). OT_S must hold
/// every cell of OT_T (an InvalidArgument naming signals.ot_s otherwise); tree_height in [1, 16].
/// spec: ALG-detection-curves
std::vector<DetectionRow> detection_curves(const std::vector<IncrementCells>& increments, const ValidationSignals& signals,
                                           int tree_height = 12);

}  // namespace fovx
