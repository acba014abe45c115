#pragma once
// `fovx map DATASET -o MAP.bt` (laser-only mapping with a remedy of §3.2) and `fovx map --view MAP.bt`.

#include <iosfwd>
#include <string>

#include "map/free_marking_approaches.hpp"

namespace fovx::cli {

struct MapRequest {
  std::string dataset_dir;
  std::string output_bt;
  ApproachConfig approach = approach_preset("C4");
  double resolution_m = 0.5;  ///< §3.2.5: d_m = 0.5 m
  bool clamping = true;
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
ApproachConfig chosen_approach(const ApproachChoice& choice);

/// Maps, writes MAP.bt, MAP.json (the summary) and MAP.png (the views), prints the summary.
int run_map(const MapRequest& request, std::ostream& out, std::ostream& err);

/// Renders the views of an existing .bt.
int run_map_view(const std::string& bt_file, const std::string& png_file, std::ostream& out);

}  // namespace fovx::cli
