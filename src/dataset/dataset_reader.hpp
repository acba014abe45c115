#pragma once
// Reads a dataset directory (docs/dataset.md) and checks it. Every problem is reported with file, line
// and field, and reading goes on past it; rows with problems are skipped and counted. Invalid laser
// readings (REP-117 nan / ±inf) are data, not problems: they are counted.

#include <filesystem>
#include <string>
#include <vector>

#include "dataset/dataset.hpp"

namespace fovx::dataset {

struct ReadingCounts {
  long long valid = 0;
  long long invalid_nan = 0;        ///< nan: no valid measurement
  long long no_echo_inf = 0;        ///< +inf: no echo within max range
  long long too_close_neg_inf = 0;  ///< −inf: closer than the minimum range
};

struct DatasetReport {
  std::vector<std::string> problems;
  ReadingCounts readings;
  int skipped_rows = 0;
  int images_checked = 0;
  bool ok() const { return problems.empty(); }
};

struct ReadOptions {
  bool verify_images = false;  ///< open every PNG and check its type and size
};

/// The manifest in text (the content of a manifest.json; source names it in errors). Throws FileError
/// naming source and line.
Manifest manifest_from_json_text(const std::string& text, const std::filesystem::path& source);

/// Everything that could be read; report says what could not and why.
Dataset read_dataset(const std::filesystem::path& directory, DatasetReport& report, const ReadOptions& options = {});

}  // namespace fovx::dataset
