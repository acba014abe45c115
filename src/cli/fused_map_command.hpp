#pragma once
// `fovx map DATASET --fusion -o MAP.bt`: the fused map OT_F of §4.5 (ALG-fused-integration), with the
// laser-only map of the same scans beside it.

#include <iosfwd>

#include "fovx/cli/map_command.hpp"

namespace fovx::cli {

/// The fused map of request.dataset_dir into request.output_bt (see run_map).
int run_fused_map(const MapRequest& request, std::ostream& out, std::ostream& err);

}  // namespace fovx::cli
