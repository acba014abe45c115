#pragma once
// spec: spec/conformance.md — running conformance vector files (`fovx conform`).

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace fovx::conformance {

struct ConformanceCounts {
  int passed = 0;
  int failed = 0;
};

/// Runs every vector in the given .jsonl files (a directory stands for the .jsonl files in it, sorted).
/// Each failure and each malformed line is reported on out as "FILE:LINE: …" and counted as failed;
/// the last line written is "N passed, N failed". With only_id, the vectors of other IDs are skipped, and
/// finding none of only_id is a failure.
ConformanceCounts run_vector_files(const std::vector<std::filesystem::path>& paths, std::ostream& out, const std::string& only_id = "");

}  // namespace fovx::conformance
