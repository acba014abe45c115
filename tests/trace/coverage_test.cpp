// The traceability check on a small synthetic project: it must see complete IDs as complete and
// report every kind of gap.
#include <algorithm>
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "fovx/trace/coverage.hpp"
#include "fovx/trace/id_dossier.hpp"
#include "fovx/trace/spec_index.hpp"

namespace fs = std::filesystem;

namespace {

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

const std::string kHeader = "{\"header\": {\"source\": \"test\"}}\n";

std::string vector_lines(const std::string& id, int count) {
  std::string lines;
  for (int i = 0; i < count; ++i) lines += "{\"id\": \"" + id + "\", \"in\": {}, \"out\": {}, \"tol\": {\"abs\": 0, \"why\": \"t\"}}\n";
  return lines;
}

// A project in which EQ-9.1 is complete, EQ-9.2 lacks its property test and has two vectors only,
// EQ-9.3 is planned, and section 9.9 is planned as a whole.
// Each test case gets its own directory: ctest runs them in parallel.
fs::path synthetic_project(const std::string& name) {
  const fs::path root = fs::temp_directory_path() / ("fovx_trace_test_" + name);
  fs::remove_all(root);
  write(root / "spec/9.1-demo.md", "# 9.1\n### EQ-9.1 complete\nsee ERR-9.1\n### EQ-9.2 partial\n### EQ-9.3 later\nStatus: planned\n");
  write(root / "spec/9.9-later.md", "# 9.9\nStatus: planned\n### EQ-9.9 all later\n");
  write(root / "spec/errata.md", "## ERR-9.1 something\n");
  write(root / "src/m/f.hpp", "/// spec: EQ-9.1\nint f();\n/// spec: EQ-9.2\nint g();\n");
  write(root / "tests/t.cpp",
        "TEST_CASE(\"a\", \"[EQ-9.1][analytic]\")\nTEST_CASE(\"b\", \"[EQ-9.1][property][ERR-9.1]\")\n"
        "TEST_CASE(\"c\", \"[EQ-9.2][analytic]\")\n");
  write(root / "fixtures/vectors/a.jsonl", kHeader + vector_lines("EQ-9.1", 3) + vector_lines("EQ-9.2", 2));
  return root;
}

bool has_problem(const fovx::trace::CoverageReport& r, const std::string& text) {
  for (const auto& p : r.problems) {
    if (p.find(text) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("traceability: complete, partial and planned IDs", "[trace]") {
  const fs::path root = synthetic_project("complete");
  const auto report = fovx::trace::coverage_of(root);
  std::ostringstream table;
  fovx::trace::print_coverage(report, table);
  INFO(table.str());
  REQUIRE(report.sections.size() == 2);
  CHECK(report.sections[0].ids == 3);
  CHECK(report.sections[0].planned == 1);
  CHECK(report.sections[0].with_function == 2);
  CHECK(report.sections[0].with_property == 1);
  CHECK(report.sections[0].with_vectors == 1);
  CHECK(report.sections[1].planned == 1);
  CHECK(report.problems.size() == 1);
  CHECK(has_problem(report, "EQ-9.2 lacks [property] test, conformance vectors (2 < 3)"));
  CHECK(table.str().find("planned") != std::string::npos);
}

TEST_CASE("traceability: unknown IDs and unpinned errata are problems", "[trace]") {
  const fs::path root = synthetic_project("unknown");
  write(root / "src/m/g.hpp", "/// spec: EQ-9.7\n");
  write(root / "tests/u.cpp", "TEST_CASE(\"d\", \"[EQ-9.8][analytic]\")\n");
  write(root / "spec/errata.md", "## ERR-9.1 something\n## ERR-9.2 unpinned\n");
  write(root / "spec/9.9-later.md", "Status: planned\n### EQ-9.9 all later\ncites ERR-9.5\n");
  const auto report = fovx::trace::coverage_of(root);
  CHECK(has_problem(report, "code cites EQ-9.7, which the spec does not define"));
  CHECK(has_problem(report, "a test cites EQ-9.8, which the spec does not define"));
  CHECK(has_problem(report, "ERR-9.2 has no test that pins it"));
  CHECK(has_problem(report, "cites ERR-9.5, which spec/errata.md does not define"));
}

TEST_CASE("the project's spec numbers chapter 4 as printed, without EQ-4.15", "[ERR-4.1][analytic]") {
  const auto spec = fovx::trace::read_spec(fs::path(FOVX_SOURCE_DIR) / "spec");
  auto defined = [&](const std::string& id) {
    return std::any_of(spec.entries.begin(), spec.entries.end(), [&](const auto& e) { return e.id == id; });
  };
  CHECK(defined("EQ-4.14"));
  CHECK(defined("EQ-4.16"));
  CHECK_FALSE(defined("EQ-4.15"));
  for (int n = 1; n <= 63; ++n) CHECK(defined("EQ-2." + std::to_string(n)));
}

TEST_CASE("traceability: planned errata are listed, not checked, and an empty root is a problem", "[trace]") {
  const fs::path root = synthetic_project("planned_errata");
  write(root / "spec/errata.md",
        "## ERR-9.1 something\n## ERR-9.10 later\nStatus: planned\n## ERR-9.3 also later\n"
        "Status: planned\n## ERR-9.4 unpinned\n");
  const auto report = fovx::trace::coverage_of(root);
  CHECK(report.errata == 4);
  CHECK(report.planned_errata == std::vector<std::string>{"ERR-9.3", "ERR-9.10"});  // numeric order
  CHECK_FALSE(has_problem(report, "ERR-9.3"));
  CHECK_FALSE(has_problem(report, "ERR-9.10"));
  CHECK(has_problem(report, "ERR-9.4 has no test that pins it"));
  REQUIRE(report.planned.size() == 2);
  CHECK(report.planned[0].rfind("EQ-9.3 — later (spec/9.1-demo.md:", 0) == 0);
  const auto empty = fovx::trace::coverage_of(fs::temp_directory_path() / "fovx_trace_test_no_such_project");
  CHECK(has_problem(empty, "no spec section files found"));
}

TEST_CASE("fovx trace ID: the entry, its errata, functions, tests and vectors, and what is missing", "[trace]") {
  const fs::path root = synthetic_project("dossier");
  const auto complete = fovx::trace::id_dossier(root, "EQ-9.1");
  REQUIRE(complete.has_value());
  CHECK(complete->entry.title == "complete");
  CHECK(complete->spec_text == std::vector<std::string>{"see ERR-9.1"});
  CHECK(complete->errata == std::vector<std::string>{"ERR-9.1 — something"});
  REQUIRE(complete->functions.size() == 1);
  CHECK(complete->functions[0].signature == "int f()");
  CHECK(complete->functions[0].where.line == 1);
  REQUIRE(complete->tests.size() == 2);
  CHECK(complete->tests[0].title == "a");
  CHECK(complete->tests[0].kind == "analytic");
  CHECK(complete->tests[1].kind == "property");
  REQUIRE(complete->vectors.size() == 1);
  CHECK(complete->vectors[0].vectors == 3);
  CHECK(complete->vectors[0].source == "test");
  CHECK(complete->eval_call == "fovx eval EQ-9.1 <<< '{}'");
  CHECK(complete->eval_vector.line == 2);
  CHECK(complete->missing.empty());
  std::ostringstream screen;
  fovx::trace::print_dossier(*complete, root, screen);
  CHECK(screen.str().find("src/m/f.hpp:1  int f()") != std::string::npos);
  CHECK(screen.str().find("traceability: complete") != std::string::npos);
  CHECK(screen.str().find("check: fovx conform fixtures/vectors/a.jsonl --id EQ-9.1\ntry: fovx eval EQ-9.1 <<< '{}'") != std::string::npos);

  const auto partial = fovx::trace::id_dossier(root, "EQ-9.2");
  REQUIRE(partial.has_value());
  CHECK(partial->missing == std::vector<std::string>{"a [property] test", "3 conformance vectors"});
  CHECK(partial->errata.empty());
  CHECK(fovx::trace::id_dossier(root, "EQ-9.3")->missing.front() == "everything: the entry is planned");
  CHECK_FALSE(fovx::trace::id_dossier(root, "EQ-9.7").has_value());
}
