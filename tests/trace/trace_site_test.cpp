// The auditor's lookups by hand: equation numbers in the forms the dissertation prints them, the seed's
// lines that print an equation, the source excerpts of the site, and the site of a small project.
#include <catch2/catch.hpp>
#include <fstream>
#include <regex>
#include <sstream>

#include "fovx/trace/id_dossier.hpp"
#include "fovx/trace/trace_site.hpp"

namespace fs = std::filesystem;
using namespace fovx::trace;

namespace {

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

std::string read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::string kVector = "{\"id\": \"EQ-9.1\", \"in\": {\"x\": 1}, \"out\": {}, \"tol\": {\"abs\": 0, \"why\": \"t\"}}\n";

// EQ-9.1 complete and printed by the seed both as "(9.1)" and "\tag{9.1}"; ERR-9.1 names it. ALG-demo has
// a function and one vector only.
fs::path project_with_seed(const std::string& name) {
  const fs::path root = fs::temp_directory_path() / ("fovx_trace_site_test_" + name);
  fs::remove_all(root);
  write(root / "spec/9.1-demo.md", "# 9.1\nDissertation §9.1, p. 9.\n### EQ-9.1 — complete\nPrinted: x.\n### ALG-demo — an algorithm\n");
  write(root / "spec/errata.md", "# Errata\n## ERR-9.1 — eq. 9.1 is off\nEQ-9.1 prints y; there is no equation 9.15.\n");
  write(
      root / "src/m/f.hpp",
      "// spec: EQ-9.1\n/// Why f.\n/// spec: EQ-9.1\nint f(int a,\n      int b);\n/// spec: ALG-demo\ninline int g() {\n  return 1;\n}\n");
  write(root / "tests/t.cpp",
        "TEST_CASE(\"a\", \"[EQ-9.1][analytic][ERR-9.1]\") {\n  CHECK(f(1, 2) == 3);\n}\n"
        "TEST_CASE(\"b\", \"[EQ-9.1][property]\") {\n  CHECK(true);\n}\n");
  const std::string long_vector = "{\"id\": \"ALG-demo\", \"in\": {\"x\": \"" + std::string(300, 'x') + "\"}, \"out\": {}}\n";
  write(root / "fixtures/vectors/a.jsonl", "{\"header\": {\"source\": \"by hand\"}}\n" + kVector + kVector + kVector + long_vector);
  write(root / "seed.txt", "Text that cites (9.1) in prose.\n$$x = y \\quad (9.1)$$\n$$z \\tag{9.1}$$\n$$w \\quad (9.10)$$\n");
  return root;
}

}  // namespace

TEST_CASE("equation numbers are read in every form the dissertation and its readers write them", "[trace]") {
  for (const char* form : {"2.20", "(2.20)", "\\tag{2.20}", "eq. 2.20", "Eq 2.20", "Gl. 2.20", "EQ-2.20", " ( 2.20 ) "}) {
    INFO(form);
    CHECK(equation_number_of(form) == std::optional<std::string>("2.20"));
  }
  for (const char* other : {"ALG-canny", "2", "2.20.1", "fig. 2.20", "ERR-2.7", ""}) {
    INFO(other);
    CHECK_FALSE(equation_number_of(other).has_value());
  }
}

TEST_CASE("the seed's lines that print an equation: display equations first, no longer numbers", "[trace]") {
  const std::vector<std::string> seed{"cites (9.1) in prose", "$$x \\quad (9.1)$$", "$$z \\tag{9.1}$$", "$$w \\quad (9.10)$$",
                                      "$$v \\tag{19.1}$$"};
  const std::vector<SeedLine> lines = seed_lines_printing(seed, "9.1");
  REQUIRE(lines.size() == 3);
  CHECK(lines[0].line == 2);
  CHECK(lines[1].line == 3);
  CHECK(lines[2].line == 1);
  CHECK(seed_lines_printing(seed, "9.2").empty());
}

TEST_CASE("errata that name an equation number without an entry of its own", "[trace]") {
  const std::vector<ErratumText> errata{
      {"ERR-4.1", "there is no equation 4.15", {}}, {"ERR-4.2", "eq. 4.150", {"see 14.15"}}, {"ERR-4.3", "other", {"eqs. 4.14 and 4.15."}}};
  CHECK(errata_naming_equation(errata, "4.15") == std::vector<std::string>{"ERR-4.1 — there is no equation 4.15", "ERR-4.3 — other"});
}

TEST_CASE("source excerpts: the comment above, up to the semicolon or the closing brace, strings not counted", "[trace]") {
  const std::vector<std::string> file{"int before;",
                                      "/// Why.",
                                      "/// spec: EQ-1.1",
                                      "int f(int a,",
                                      "      int b);",
                                      "int after;",
                                      "TEST_CASE(\"t\", \"[x]\") {",
                                      "  const char* s = \"}\"; // }",
                                      "  auto r = R\"({\"a\": 1})\";",
                                      "  if (r) { ++x; }",
                                      "}",
                                      "int next;"};
  const auto numbers = [](const std::vector<SourceLine>& lines) {
    std::vector<int> n;
    for (const SourceLine& l : lines) n.push_back(l.line);
    return n;
  };
  CHECK(numbers(source_excerpt(file, 3, 60)) == std::vector<int>{2, 3, 4, 5});
  CHECK(numbers(source_excerpt(file, 7, 60)) == std::vector<int>{7, 8, 9, 10, 11});
  CHECK(numbers(source_excerpt(file, 7, 2)) == std::vector<int>{7, 8});
  CHECK(source_excerpt(file, 13, 60).empty());
  CHECK(source_excerpt(file, 0, 60).empty());
}

TEST_CASE("fovx trace ID with a seed shows the printed equation", "[trace]") {
  const fs::path root = project_with_seed("dossier");
  const TraceSources sources = read_trace_sources(root, root / "seed.txt");
  const auto d = id_dossier(sources, "EQ-9.1");
  REQUIRE(d.has_value());
  REQUIRE(d->printed.size() == 3);
  CHECK(d->printed[0].text == "$$x = y \\quad (9.1)$$");
  CHECK(d->errata == std::vector<std::string>{"ERR-9.1 — eq. 9.1 is off"});
  std::ostringstream screen;
  print_dossier(*d, root, screen);
  CHECK(screen.str().find("printed (seed line 2): $$x = y \\quad (9.1)$$") != std::string::npos);
  CHECK(read_trace_sources(root, root / "no-such-seed.txt").seed_lines.empty());
  // A call too long for the screen is named by its vector instead.
  std::ostringstream long_call;
  print_dossier(*id_dossier(sources, "ALG-demo"), root, long_call);
  CHECK(long_call.str().find("try: fovx eval ALG-demo with the inputs (\"in\") of fixtures/vectors/a.jsonl:5 on stdin (") !=
        std::string::npos);
}

TEST_CASE("fovx trace --html: one page per ID with its sources, the errata, and links that resolve", "[trace]") {
  const fs::path root = project_with_seed("site");
  const fs::path dir = root / "site";
  const SiteSummary site = write_trace_site(read_trace_sources(root, root / "seed.txt"), dir);
  CHECK(site.id_pages == 2);
  CHECK(site.errata == 1);
  CHECK(site.problems == 1);  // ALG-demo has a function and nothing else
  const std::string index = read(dir / "index.html");
  CHECK(index.find("<tr data-id=\"ALG-demo\" data-title=\"an algorithm\" data-eq=\"\">") != std::string::npos);
  CHECK(index.find("data-eq=\"9.1\"><td><a href=\"id/EQ-9.1.html\">") != std::string::npos);
  CHECK(index.find("class=\"missing\">missing") != std::string::npos);
  const std::string eq = read(dir / "id/EQ-9.1.html");
  CHECK(eq.find("$$z \\tag{9.1}$$") != std::string::npos);
  CHECK(eq.find("<span class=\"n\">5</span>        int b);") != std::string::npos);
  CHECK(eq.find("CHECK(f(1, 2) == 3);") != std::string::npos);
  CHECK(eq.find("href=\"../errata.html#ERR-9.1\"") != std::string::npos);
  CHECK(read(dir / "id/ALG-demo.html").find("  return 1;") != std::string::npos);
  const std::string errata = read(dir / "errata.html");
  CHECK(errata.find("<section id=\"ERR-9.1\">") != std::string::npos);
  CHECK(errata.find("href=\"id/EQ-9.1.html\"") != std::string::npos);
  // Every relative link of every page names a file of the site.
  const std::regex href("href=\"([^\"#]+)(#[^\"]*)?\"");
  for (const fs::path& page : {dir / "index.html", dir / "errata.html", dir / "id/EQ-9.1.html", dir / "id/ALG-demo.html"}) {
    const std::string html = read(page);
    for (std::sregex_iterator it(html.begin(), html.end(), href), end; it != end; ++it) {
      INFO(page.string() << " -> " << (*it)[1]);
      CHECK(fs::is_regular_file(page.parent_path() / std::string((*it)[1])));
    }
  }
}
