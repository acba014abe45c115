#pragma once
// `fovx map DATASET -o MAP.bt` (laser-only mapping with a remedy of §3.2) and `fovx map --view MAP.bt|MAP.ot`.

#include <iosfwd>
#include <limits>
#include <optional>
#include <string>

#include "fovx/cli/dataset_input.hpp"
#include "fovx/cli/map_outputs.hpp"
#include "fovx/map/free_marking_approaches.hpp"

namespace fovx::cli {

/// `--fusion`: the fused map OT_F of §4.5 (ALG-fused-integration) beside the laser-only one.
struct FusionRequest {
  double step_rad = 0.0;  ///< Δ_s; 0: the map's cell seen at the laser's Z_max, d_m/Z_max (spec/4.5, ERR-4.20)
  double z_min_m = 10.0;  ///< Z_min of EQ-4.14
  double z_max_f_m = std::numeric_limits<double>::infinity();  ///< Z_max,F: none, as Table 4.2 (ERR-4.22)
  std::string combination = "product";                         ///< or "minimum" (ERR-4.16)
  int buffered_scans = 9;                                      ///< n_buf of the laser buffer
  std::string point_rule = "C";           ///< the p̃ rays' free-marking rule: C with the map's tolerances (ERR-4.19), keep, or plain
  std::string snapshot_weight = "point";  ///< point as printed, or cell: one update per cell and snapshot (ERR-4.20)
};

struct MapRequest {
  std::string dataset_dir;
  std::string output_bt;
  ApproachParameters approach = approach_preset("C4");
  double resolution_m = 0.5;  ///< §3.2.5: d_m = 0.5 m
  bool clamping = true;
  std::optional<FusionRequest> fusion;
  DamagedRows damaged_rows = DamagedRows::refuse;  ///< --skip-bad-rows
  MapFrame frame = MapFrame::ned;                  ///< --enu
  bool quiet = false;                              ///< no progress on stderr (--quiet)
};

/// The approach of --preset, or of --integration with its parameters (the defaults of A3, B4 and C4).
struct ApproachChoice {
  std::string preset;
  std::string integration;
  int levels = 2;
  int buffered_scans = 80;
  int th_free = 2;
  int th_occ = 8;
};
ApproachParameters chosen_approach(const ApproachChoice& choice);

/// Maps, writes MAP.bt, MAP.json (the summary) and MAP.png (the views), prints the summary. With fusion,
/// MAP.bt is OT_F, and MAP_laser.bt/.png (the laser-only map of the same run) and MAP_added.png (the cells
/// occupied in OT_F but not in it) come beside it.
int run_map(const MapRequest& request, std::ostream& out, std::ostream& err);

/// Renders the views of an existing .bt or .ot (coloured by p only from a .ot, which holds it); frame
/// is the one the file was written in (--enu).
int run_map_view(const std::string& map_file, const std::string& png_file, MapFrame frame, std::ostream& out, std::ostream& err);

}  // namespace fovx::cli
