// JSON read for people: values keep their lines, bad values are reported as file:line and field.
#include <catch2/catch.hpp>

#include "fovx/core/file_error.hpp"
#include "fovx/core/located_json.hpp"

namespace {

using namespace fovx;

const std::string kText =
    "{\n"
    "  \"laser\": {\n"
    "    \"max_range_m\": -3,\n"
    "    \"name\": \"utm\"\n"
    "  },\n"
    "  \"list\": [1,\n"
    "           2,\n"
    "           \"three\"]\n"
    "}\n";

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const FileError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("every member and element remembers its line", "[core][analytic]") {
  const LocatedJson doc = parse_located_json(kText, "s.json");
  const JsonField root = JsonField::root_of(doc);
  CHECK(root["laser"].line() == 2);
  CHECK(root["laser"]["max_range_m"].line() == 3);
  CHECK(root["laser"]["name"].line() == 4);
  CHECK(root["list"].elements()[0].line() == 6);
  CHECK(root["list"].elements()[2].line() == 8);
  CHECK(root.keys() == std::vector<std::string>{"laser", "list"});
}

TEST_CASE("a bad value names file, line and field", "[core][analytic]") {
  const LocatedJson doc = parse_located_json(kText, "s.json");
  const JsonField root = JsonField::root_of(doc);
  CHECK(message_of([&] { root["laser"]["max_range_m"].positive(); }) == "s.json:3: field 'laser/max_range_m': must be > 0, got -3");
  CHECK(message_of([&] { root["list"].elements()[2].number(); }) == "s.json:8: field 'list/2': must be a number, not string");
  CHECK(message_of([&] { root["laser"]["beams"]; }) == "s.json:2: field 'laser': the required member 'beams' is missing");
  CHECK(message_of([&] { root["laser"].require_only_keys({"max_range_m"}); }) ==
        "s.json:4: field 'laser/name': unknown member (expected one of: max_range_m)");
  CHECK(message_of([&] { root["laser"]["name"].integer_in(0, 3); }).find("must be an integer") != std::string::npos);
}

TEST_CASE("a syntax error names its line", "[core][analytic]") {
  CHECK(message_of([] { parse_located_json("{\n  \"a\": 1,\n  \"b\": }\n", "bad.json"); }).rfind("bad.json:3: not valid JSON", 0) == 0);
  CHECK(message_of([] { read_located_json("/nonexistent/x.json"); }) == "/nonexistent/x.json: cannot be read");
}

TEST_CASE("a member named twice in one object is an error at its second line", "[core][analytic]") {
  CHECK(message_of([] { parse_located_json("{\n  \"a\": 1,\n  \"b\": {\"c\": 2,\n  \"c\": 3}\n}\n", "dup.json"); }) ==
        "dup.json:4: member 'c' appears twice in one object");
  // The same name in different objects, and equal values in an array, are no duplicates.
  CHECK_NOTHROW(parse_located_json("{\"a\": {\"c\": 1}, \"b\": {\"c\": 1}, \"l\": [1, 1]}", "ok.json"));
}

TEST_CASE("values nest at most 64 levels deep", "[core][analytic]") {
  const auto nested = [](int levels) {
    return std::string(static_cast<std::size_t>(levels), '[') + std::string(static_cast<std::size_t>(levels), ']');
  };
  CHECK_NOTHROW(parse_located_json(nested(64), "deep.json"));
  CHECK(message_of([&] { parse_located_json(nested(65), "deep.json"); }) == "deep.json:1: nested deeper than 64 levels");
  // 100 000 levels (a crash or gigabytes in the line-tracking reader before the limit) end as quickly.
  CHECK(message_of([&] { parse_located_json(nested(100000), "deep.json"); }) == "deep.json:1: nested deeper than 64 levels");
}

TEST_CASE("a number beyond a double's range is invalid JSON at its line", "[core][analytic]") {
  // nlohmann reports it as out_of_range, not as a parse error; it escaped as an uncaught exception.
  CHECK(message_of([] { parse_located_json("{\n  \"a\":\n    1e400\n}\n", "big.json"); }) ==
        "big.json:3: not valid JSON: number overflow parsing '1e400'");
}
