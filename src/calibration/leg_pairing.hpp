#pragma once
// spec: ALG-leg-pairing (spec/3.1-calibration.md) — which image corner is the apex and which leg holds
// the laser's E, decided by the data instead of assumed (ERR-3.6), and the calibration that re-decides
// it at every solution until the pairing no longer changes.

#include <optional>
#include <string>
#include <vector>

#include "fovx/calibration/extrinsic_solver.hpp"

namespace fovx {

/// One view's corners relabelled so that a is the apex, E lies on ab and F on ac.
struct LegPairing {
  CalibrationView view;
  int apex = 0;                     ///< which of the given corners is the apex: 0 = a, 1 = b, 2 = c
  int e_leg_end = 1;                ///< which of the given corners E's leg joins to the apex
  double apex_margin_px = 0.0;      ///< the smallest distance of a corner from the image line through e and f
  double leg_margin_px = 0.0;       ///< how much farther from e, f the legs cross that line the other way round
  double rms_px = 0.0;              ///< RMS of the two signed distances (EQ-3.1) of the chosen labelling
  double crossing_angle_deg = 0.0;  ///< the smaller angle at which the image line e→f meets ab and ac
  bool relabelled() const { return apex != 0 || e_leg_end != 1; }
};

/// The labelling the geometry of the projections e, f of E, F with T_c_from_l implies: the apex is the
/// corner alone on its side of the line through e and f (the scan plane separates A from B and C), and
/// E's leg is the one that line meets nearer to e. A mounting error shifts that line by some pixels,
/// the decision only when the shift exceeds the margins. nullopt when E or F projects onto or behind
/// the camera plane, e = f, or the line leaves all three corners on one side.
/// spec: ALG-leg-pairing
std::optional<LegPairing> paired_legs(const CalibrationView& view, const Mat3& K, const Mat4& T_c_from_l);

struct LegPairingOptions {
  double min_margin_px = 8.0;            ///< both margins of a pairing must reach this
  double min_crossing_angle_deg = 20.0;  ///< a scan meeting a leg more obliquely blurs E or F along it
  int max_rounds = 4;                    ///< of pairing and solving
  CalibrationSolverOptions solver;
};

/// A pairing the options accept: both margins at least min_margin_px. spec: ALG-leg-pairing
bool pairing_is_unambiguous(const LegPairing& pairing, const LegPairingOptions& options);

/// What became of one view in solve_with_paired_legs.
struct PairedViewOutcome {
  std::optional<LegPairing> pairing;  ///< at the final mounting; empty when E or F lies behind the camera
  bool used = false;
  std::string why_not;  ///< empty when used
};

struct PairedCalibration {
  std::vector<PairedViewOutcome> views;     ///< one per given view, in order
  std::optional<CalibrationResult> result;  ///< empty when fewer than 6 views could be paired
  std::string why_not;
  int rounds = 0;
  bool pairing_stable = false;  ///< the last solution paired every view as the one before
};

/// Pairs every view at `initial`, solves with the unambiguous, well-crossed ones, pairs again at the
/// solution and repeats until the pairing is stable (at most max_rounds). The given labels are only a
/// first guess: a view whose data fit another labelling better is relabelled.
/// spec: ALG-leg-pairing
PairedCalibration solve_with_paired_legs(const std::vector<CalibrationView>& views, const Mat3& K, const Mat4& initial,
                                         const LegPairingOptions& options = {});

}  // namespace fovx
