#pragma once
// Where the fovx tool finds its data without a source path compiled in: DATA is the folder
// share/fovx beside the binary's folder (<prefix>/bin/fovx → <prefix>/share/fovx). `cmake --install`
// puts the scenarios there; the build tree links scenarios/ and source/ (the checkout) there, so the
// same rule serves both (docs/install.md).

#include <filesystem>

namespace fovx::cli {

/// DATA, from /proc/self/exe; empty when the binary's own path cannot be read.
std::filesystem::path data_directory();

/// DATA/scenarios: the scenarios `fovx simulate NAME` and `fovx demo` take by name.
std::filesystem::path scenario_directory();

/// DATA/source when it exists (a build tree: the checkout it was built from); empty otherwise, since an
/// installed fovx has no sources to trace.
std::filesystem::path default_trace_root();

}  // namespace fovx::cli
