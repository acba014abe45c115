#pragma once
// `fovx edges`: the camera preprocessing chain of §4.3.1 on one image file.

#include <iosfwd>
#include <optional>
#include <string>

namespace fovx::cli {

struct EdgesRequest {
  std::string image_path;
  std::string output_path;
  std::string stages_dir;     ///< empty: no stage pictures
  std::optional<double> low;  ///< both or neither: manual thresholds
  std::optional<double> high;
  bool grey_level_histogram = false;
  bool mean_of_four = false;  ///< stage 2 as the 2×2 mean the print describes (ERR-4.2)
};

/// Runs the chain, writes the edge image (and the stages), prints one summary line; returns the exit code.
int run_edges(const EdgesRequest& request, std::ostream& out, std::ostream& err);

}  // namespace fovx::cli
