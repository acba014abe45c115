#pragma once
// `fovx fuse DATASET -o DIR`: the cooperative fusion of §4.3–4.4, one snapshot per camera frame, with the
// dissertation's pictures and, on simulated data, the comparison with the true range images.

#include <iosfwd>
#include <limits>
#include <optional>
#include <string>
#include "fovx/cli/dataset_input.hpp"

namespace fovx::cli {

struct FuseRequest {
  std::string dataset_dir;
  DamagedRows damaged_rows = DamagedRows::refuse;  ///< --skip-bad-rows
  std::string output_dir;
  std::optional<int> frame;                                    ///< pictures and the full record for this frame
  std::optional<double> time_s;                                ///< … or for the frame nearest this exposure time
  bool all = false;                                            ///< a record and the truth comparison for every frame
  int scans = 9;                                               ///< n_buf
  double z_max_f_m = std::numeric_limits<double>::infinity();  ///< Z_max,F: none, as Table 4.2 (ERR-4.22)
  bool quiet = false;                                          ///< no progress on stderr (--quiet)
};

/// Runs the fusion, writes into output_dir and reports on out (progress and problems on err); returns the
/// exit code.
int run_fuse(const FuseRequest& request, std::ostream& out, std::ostream& err);

}  // namespace fovx::cli
