#pragma once
// `fovx demo`: what exists of the pipeline, run on the built-in default scenario.

#include <filesystem>
#include <iosfwd>

namespace fovx::cli {

/// Runs the demo, writes its pictures into out_dir and reports on out; returns the exit code.
int run_demo(const std::filesystem::path& out_dir, std::ostream& out);

}  // namespace fovx::cli
