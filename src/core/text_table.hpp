#pragma once
// Comma-separated text tables as the dataset uses them (docs/dataset.md): '#' starts a comment line,
// the first other line names the columns, every cell keeps its line for error messages. Numbers are
// written and read in the C locale; "nan", "inf" and "-inf" are numbers (REP-117 readings).

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fovx {

struct TextRow {
  int line = 0;
  std::vector<std::string> cells;
};

struct TextTable {
  std::filesystem::path file;
  std::vector<std::string> header;
  std::vector<TextRow> rows;
  /// Index of a named column, or nullopt.
  std::optional<std::size_t> column(std::string_view name) const;
};

/// Reads a table; an unreadable or empty file is a FileError.
TextTable read_text_table(const std::filesystem::path& file);

/// A whole cell as a double, "nan"/"inf"/"-inf" included; nullopt when the cell is not a number.
std::optional<double> parse_number(std::string_view cell);

/// Numbers in a fixed, locale-free form: %.{significant}g, NaN always as "nan".
std::string format_number(double value, int significant_digits);

}  // namespace fovx
