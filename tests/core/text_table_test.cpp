// Text tables and the numbers in them: REP-117's non-finite readings, comments, lines.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "fovx/core/file_error.hpp"
#include "fovx/core/text_table.hpp"

using namespace fovx;

TEST_CASE("numbers, nan and ±inf are numbers, anything else is not", "[core][analytic]") {
  CHECK(*parse_number("1.5") == 1.5);
  CHECK(*parse_number("-2e-3") == -2e-3);
  CHECK(std::isnan(*parse_number("nan")));
  CHECK(*parse_number("inf") == INFINITY);
  CHECK(*parse_number("-inf") == -INFINITY);
  CHECK_FALSE(parse_number(""));
  CHECK_FALSE(parse_number("1.5x"));
  CHECK_FALSE(parse_number("one"));
  CHECK(format_number(std::nan(""), 9) == "nan");
  CHECK(format_number(-std::nan(""), 9) == "nan");
  CHECK(format_number(-INFINITY, 9) == "-inf");
  CHECK(format_number(0.1, 3) == "0.1");
}

TEST_CASE("17 significant digits read back exactly", "[core][property]") {
  rc::prop("any finite double", [](double x) {
    RC_PRE(std::isfinite(x));
    RC_ASSERT(*parse_number(format_number(x, 17)) == x);
  });
}

namespace {

// strtod as the definition of a cell's number (the whole, non-empty cell consumed), bit for bit.
bool reads_as_strtod(const std::string& cell) {
  char* end = nullptr;
  const double expected = std::strtod(cell.c_str(), &end);
  const auto got = parse_number(cell);
  if (cell.empty() || end != cell.c_str() + cell.size()) return !got;  // an empty cell is no number
  if (!got) return false;
  if (std::isnan(expected)) return std::isnan(*got);
  return std::memcmp(&*got, &expected, sizeof expected) == 0;
}

}  // namespace

TEST_CASE("a cell's number is strtod's, bit for bit, in every form strtod reads", "[core][property]") {
  for (const char* cell : {"+1.5", " 2", "0x1p3", "1e400", "-1e400", "1e-310", "4.9e-324", "2e-324", "-0", "1.", ".5", "infinity",
                           "-Infinity", "nan(12)", "1e", "--1", "1,5", "0.1e+2"}) {
    CAPTURE(cell);
    CHECK(reads_as_strtod(cell));
  }
  rc::prop("any double in %.Ng", [](double x) {
    const int digits = *rc::gen::inRange(1, 18);
    RC_ASSERT(reads_as_strtod(format_number(x, digits)));
  });
  rc::prop("any string of digits, signs, points and exponents", [] {
    const std::string cell = *rc::gen::container<std::string>(rc::gen::element('0', '1', '5', '9', '.', 'e', 'E', '-', '+'));
    RC_ASSERT(reads_as_strtod(cell));
  });
}

TEST_CASE("a table keeps the line of every row and skips comments and blank lines", "[core][analytic]") {
  const auto file = std::filesystem::temp_directory_path() / "fovx_text_table_test.csv";
  std::ofstream(file) << "# a comment\nt_s, range_m\n\n1, 2.5\n# another\n2,nan,  \n3\n";
  TextTableReader table(file);
  CHECK(table.header() == std::vector<std::string>{"t_s", "range_m"});
  TextRow row;
  REQUIRE(table.next_row(row));
  CHECK(row.line == 4);
  CHECK(row.cells == std::vector<std::string>{"1", "2.5"});
  // The row's storage is reused: a longer row and then a shorter one keep exactly their own cells.
  REQUIRE(table.next_row(row));
  CHECK(row.line == 6);
  CHECK(row.cells == std::vector<std::string>{"2", "nan", ""});
  REQUIRE(table.next_row(row));
  CHECK(row.line == 7);
  CHECK(row.cells == std::vector<std::string>{"3"});
  CHECK_FALSE(table.next_row(row));
  CHECK(data_rows_in(file) == 3);  // the rows the reader gave, for progress reports
  std::ofstream(file) << "# nothing but a comment\n";
  CHECK(data_rows_in(file) == 0);
  CHECK(data_rows_in(file.string() + ".missing") == 0);
  CHECK_THROWS_AS(TextTableReader(file), FileError);
  CHECK_THROWS_AS(TextTableReader(file.string() + ".missing"), FileError);
  std::filesystem::remove(file);
}
