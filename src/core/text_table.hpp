#pragma once
// Comma-separated text tables as the dataset uses them (docs/dataset.md): '#' starts a comment line,
// the first other line names the columns, every cell keeps its line for error messages. Numbers are
// written and read in the C locale; "nan", "inf" and "-inf" are numbers (REP-117 readings).

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fovx {

struct TextRow {
  int line = 0;
  std::vector<std::string> cells;
};

/// Reads a table row by row: a dataset's tables (700 000 rows of truth) are never held whole, only
/// what the caller keeps of each row.
class TextTableReader {
public:
  /// Opens file and reads up to its header; an unreadable file or one without a header is a FileError.
  explicit TextTableReader(const std::filesystem::path& file);
  const std::filesystem::path& file() const { return file_; }
  const std::vector<std::string>& header() const { return header_; }
  /// The next row into row, reusing its cells' storage; false after the last row.
  bool next_row(TextRow& row);

private:
  std::filesystem::path file_;
  std::ifstream in_;
  std::vector<std::string> header_;
  std::string line_;
  int line_number_ = 0;
};

/// The rows of file below its header (lines neither blank nor comments), for progress reports; 0 for a
/// file that cannot be read.
long long data_rows_in(const std::filesystem::path& file);

/// A whole cell as a double, "nan"/"inf"/"-inf" included; nullopt when the cell is not a number.
std::optional<double> parse_number(std::string_view cell);

/// Numbers in a fixed, locale-free form: %.{significant}g, NaN always as "nan".
std::string format_number(double value, int significant_digits);

}  // namespace fovx
