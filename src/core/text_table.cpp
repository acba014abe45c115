#include "core/text_table.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "core/file_error.hpp"

namespace fovx {
namespace {

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    std::string cell = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto first = cell.find_first_not_of(" \t");
    const auto last = cell.find_last_not_of(" \t\r");
    cells.push_back(first == std::string::npos ? std::string() : cell.substr(first, last - first + 1));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

bool is_blank_or_comment(const std::string& line) {
  const auto first = line.find_first_not_of(" \t\r");
  return first == std::string::npos || line[first] == '#';
}

}  // namespace

std::optional<std::size_t> TextTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  return std::nullopt;
}

TextTable read_text_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw FileError(file, 0, "", "cannot be read");
  TextTable table;
  table.file = file;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (is_blank_or_comment(line)) continue;
    if (table.header.empty()) {
      table.header = split_cells(line);
    } else {
      table.rows.push_back(TextRow{number, split_cells(line)});
    }
  }
  if (table.header.empty()) throw FileError(file, 0, "", "is empty (no header line naming the columns)");
  return table;
}

std::optional<double> parse_number(std::string_view cell) {
  if (cell.empty()) return std::nullopt;
  const std::string text(cell);
  if (text == "nan" || text == "NaN") return std::nan("");
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  return value;
}

std::string format_number(double value, int significant_digits) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant_digits, value);
  return buffer;
}

}  // namespace fovx
