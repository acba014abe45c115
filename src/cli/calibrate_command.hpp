#pragma once
// `fovx calibrate DATASET`: the extrinsic camera–laser calibration of §3.1 on a calibration dataset.

#include <iosfwd>
#include <string>
#include "fovx/cli/dataset_input.hpp"

namespace fovx::cli {

struct CalibrateRequest {
  std::string dataset_dir;
  DamagedRows damaged_rows = DamagedRows::refuse;  ///< --skip-bad-rows
  std::string output_json;                         ///< empty: DATASET/calibration.json
  std::string overlays_dir;                        ///< empty: no overlay pictures
  std::string ef_rule = "projection";              ///< E, F by eq. 3.3 as printed, or "beam-on-line" (ERR-3.5)
};

/// Detects, solves, prints each pair's outcome and the result (and its error against the truth).
int run_calibrate(const CalibrateRequest& request, std::ostream& out, std::ostream& err);

}  // namespace fovx::cli
