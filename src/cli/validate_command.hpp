#pragma once
// `fovx validate DATASET -o DIR`: §4.6.2 on a simulated dataset — the trees OT_T, OT_L,1:i, OT_F,1:i, OT_S
// and OT_G (ALG-validation-trees), Table 4.3 after every scan and the curves of Figs. 4.36–4.38
// (ALG-detection-curves), as CSV, JSON and pictures (docs/validation.md).

#include <filesystem>
#include <iosfwd>
#include <string>
#include "fovx/cli/dataset_input.hpp"

#include "fovx/cli/map_command.hpp"

namespace fovx::cli {

struct ValidateRequest {
  std::string dataset_dir;
  DamagedRows damaged_rows = DamagedRows::refuse;  ///< --skip-bad-rows
  std::filesystem::path out_dir;
  int camera_step_px = 2;  ///< OT_G: every this many pixels of each true range image
  int tree_height = 12;    ///< h of n = 8^h (ERR-4.14)
  FusionRequest fusion;    ///< the fused map's options, as fovx map --fusion takes them
  bool quiet = false;      ///< no progress on stderr (--quiet)
};

/// Writes DIR/curves.csv, summary.json, the figures and the trees; prints the end values and the checks.
/// Returns 0, or 1 when a check of the issue fails (OT_L,1:n ≠ OT_T, or d'_S,F ≤ d'_T,F at the end).
int run_validate(const ValidateRequest& request, std::ostream& out, std::ostream& err);

}  // namespace fovx::cli
