#pragma once
// The HTML report of `fovx demo`: what the main job wrote, read back from its directory and set beside
// the dissertation's numbers, with every picture embedded and the commands that make each one.

#include <filesystem>

namespace fovx::cli {

/// The files the demo wrote: meadow in full, and the second scenario validated.
struct DemoOutputs {
  std::filesystem::path dir;         ///< the demo's directory
  std::filesystem::path dataset;     ///< the simulated dataset
  std::filesystem::path fuse_dir;    ///< fovx fuse's pictures of one frame
  std::filesystem::path validation;  ///< fovx validate's directory
  int fused_frame = 0;
  std::filesystem::path second_dataset;     ///< the second scenario (facade), simulated
  std::filesystem::path second_validation;  ///< and validated
};

/// The report's name in the demo's directory.
inline constexpr const char* kReportFile = "report.html";

/// Writes dir/report.html (atomically); FileError naming a file the demo should have written and did not.
std::filesystem::path write_demo_report(const DemoOutputs& outputs);

}  // namespace fovx::cli
