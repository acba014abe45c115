// Text tables and the numbers in them: REP-117's non-finite readings, comments, lines.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <rapidcheck.h>
#include <rapidcheck/catch.h>

#include "core/file_error.hpp"
#include "core/text_table.hpp"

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

TEST_CASE("a table keeps the line of every row and skips comments and blank lines", "[core][analytic]") {
  const auto file = std::filesystem::temp_directory_path() / "fovx_text_table_test.csv";
  std::ofstream(file) << "# a comment\nt_s, range_m\n\n1, 2.5\n# another\n2,nan\n";
  const TextTable table = read_text_table(file);
  CHECK(table.header == std::vector<std::string>{"t_s", "range_m"});
  REQUIRE(table.rows.size() == 2);
  CHECK(table.rows[0].line == 4);
  CHECK(table.rows[1].line == 6);
  CHECK(table.rows[0].cells == std::vector<std::string>{"1", "2.5"});
  CHECK(*table.column("range_m") == 1);
  std::ofstream(file) << "# nothing but a comment\n";
  CHECK_THROWS_AS(read_text_table(file), FileError);
  std::filesystem::remove(file);
}
