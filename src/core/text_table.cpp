#include "fovx/core/text_table.hpp"

#include <algorithm>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "fovx/core/file_error.hpp"

namespace fovx {
namespace {

// The cells of line, without surrounding blanks, into cells (whose strings keep their storage).
void split_cells(std::string_view line, std::vector<std::string>& cells) {
  std::size_t count = 0;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    std::string_view cell = line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    const auto first = cell.find_first_not_of(" \t");
    const auto last = cell.find_last_not_of(" \t\r");
    cell = first == std::string_view::npos ? std::string_view() : cell.substr(first, last - first + 1);
    if (count == cells.size()) cells.emplace_back();
    cells[count++].assign(cell);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  cells.resize(count);
}

bool is_blank_or_comment(const std::string& line) {
  const auto first = line.find_first_not_of(" \t\r");
  return first == std::string::npos || line[first] == '#';
}

}  // namespace

TextTableReader::TextTableReader(const std::filesystem::path& file) : file_(file), in_(file) {
  if (!in_) throw FileError(file, 0, "", "cannot be read");
  TextRow header;
  if (!next_row(header)) throw FileError(file, 0, "", "is empty (no header line naming the columns)");
  header_ = std::move(header.cells);
}

bool TextTableReader::next_row(TextRow& row) {
  while (std::getline(in_, line_)) {
    ++line_number_;
    if (is_blank_or_comment(line_)) continue;
    row.line = line_number_;
    split_cells(line_, row.cells);
    return true;
  }
  return false;
}

long long data_rows_in(const std::filesystem::path& file) {
  std::ifstream in(file);
  long long lines = 0;
  for (std::string line; std::getline(in, line);) lines += is_blank_or_comment(line) ? 0 : 1;
  return std::max(lines - 1, 0LL);
}

std::optional<double> parse_number(std::string_view cell) {
  if (cell.empty()) return std::nullopt;
  // from_chars is four times faster than strtod and rounds as correctly; strtod stays the definition
  // for everything from_chars refuses or reads differently ('+', hexadecimal, overflow, NaN payloads).
  double fast = 0.0;
  const auto [end_of_number, error] = std::from_chars(cell.data(), cell.data() + cell.size(), fast);
  if (error == std::errc() && end_of_number == cell.data() + cell.size() && !std::isnan(fast)) return fast;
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
