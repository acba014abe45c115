#include "fovx/cli/dataset_input.hpp"

#include <filesystem>
#include <ostream>

#include "fovx/core/file_error.hpp"

namespace fovx::cli {
namespace {

std::string counted(std::size_t n, const std::string& noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

}  // namespace

void require_dataset_directory(const std::string& dataset_dir) {
  if (!std::filesystem::is_directory(dataset_dir)) throw FileError(dataset_dir, 0, "", "is not a directory");
}

void accept_dataset_report(const std::string& dataset_dir, const std::string& command, DamagedRows rows,
                           const dataset::DatasetReport& report, std::ostream& err) {
  if (report.ok()) return;
  for (const auto& problem : report.problems) err << problem << "\n";
  const std::string count = counted(report.problems.size(), "problem");
  if (rows == DamagedRows::refuse) {
    throw FileError(
        dataset_dir, 0, "",
        "the dataset check found " + count + " (above); repair the dataset, or give --skip-bad-rows to use the rows that could be read");
  }
  err << command << ": " << dataset_dir << ": " << count << "; skipped " << counted(static_cast<std::size_t>(report.skipped_rows), "row")
      << ", using the rest (--skip-bad-rows)\n";
}

dataset::Dataset consumed_dataset(const std::string& dataset_dir, const std::string& command, DamagedRows rows, std::ostream& err) {
  require_dataset_directory(dataset_dir);
  dataset::DatasetReport report;
  dataset::Dataset data = dataset::read_dataset(dataset_dir, report);
  accept_dataset_report(dataset_dir, command, rows, report, err);
  return data;
}

}  // namespace fovx::cli
