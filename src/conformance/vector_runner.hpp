#pragma once
// spec: spec/conformance.md — running conformance vector files (`fovx conform`).

#include <filesystem>
#include <iosfwd>
#include <vector>

namespace fovx::conformance {

struct ConformanceCounts {
  int passed = 0;
  int failed = 0;
};

/// Runs every vector in the given .jsonl files (a directory stands for the .jsonl files in it, sorted).
/// Each failure and each malformed line is reported on out as "FILE:LINE: …" and counted as failed;
/// the last line written is "N passed, N failed".
ConformanceCounts run_vector_files(const std::vector<std::filesystem::path>& paths, std::ostream& out);

}  // namespace fovx::conformance
