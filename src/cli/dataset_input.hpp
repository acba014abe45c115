#pragma once
// The dataset a command consumes (map, fuse, validate, calibrate): read and checked as `fovx dataset
// check` does, and refused when the check fails unless the user chose to skip the bad rows.

#include <iosfwd>
#include <string>

#include "fovx/dataset/dataset_reader.hpp"

namespace fovx::cli {

/// What a consuming command does with a dataset whose check reports problems.
enum class DamagedRows { refuse, skip };

/// Throws a FileError naming dataset_dir when it is not a directory.
void require_dataset_directory(const std::string& dataset_dir);

/// What consumed_dataset does with a check's report: nothing when it is clean; otherwise every problem
/// goes to err, and rows = refuse throws, rows = skip reports the skipped rows.
void accept_dataset_report(const std::string& dataset_dir, const std::string& command, DamagedRows rows,
                           const dataset::DatasetReport& report, std::ostream& err);

/// Reads dataset_dir for command ("fovx map", …). Every problem goes to err with its file and line.
/// With problems, rows = refuse throws a FileError naming the directory, the count and the option
/// that goes on (--skip-bad-rows); rows = skip says on err how many rows were skipped and returns
/// what could be read.
dataset::Dataset consumed_dataset(const std::string& dataset_dir, const std::string& command, DamagedRows rows, std::ostream& err);

}  // namespace fovx::cli
