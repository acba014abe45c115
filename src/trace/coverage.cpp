#include "fovx/trace/coverage.hpp"

#include <algorithm>
#include <iomanip>
#include <map>
#include <ostream>
#include <set>

#include "fovx/trace/spec_index.hpp"

namespace fovx::trace {
namespace {

namespace fs = std::filesystem;

struct Evidence {
  bool function = false;
  bool analytic = false;
  bool property = false;
  int vectors = 0;
};

std::string at(const Location& where) { return where.file + ":" + std::to_string(where.line); }

// Locations are reported relative to the project root, as a reviewer would type them.
void make_relative(std::vector<Citation>& citations, const fs::path& root) {
  for (Citation& c : citations) c.where.file = fs::relative(c.where.file, root).string();
}

std::string fraction(int have, int of) { return std::to_string(have) + "/" + std::to_string(of); }

bool is_erratum(const std::string& id) { return id.rfind("ERR-", 0) == 0; }

// ERR-4.3 before ERR-4.10: chapter, then number.
bool erratum_order(const std::string& a, const std::string& b) {
  const auto key = [](const std::string& id) {
    const std::size_t dot = id.find('.');
    return std::make_pair(std::stoi(id.substr(4, dot - 4)), std::stoi(id.substr(dot + 1)));
  };
  return key(a) < key(b);
}

void check_known(const std::vector<Citation>& citations, const std::set<std::string>& known, const char* what,
                 std::vector<std::string>& problems) {
  for (const Citation& c : citations) {
    if (!known.contains(c.id)) problems.push_back(at(c.where) + ": " + what + " cites " + c.id + ", which the spec does not define");
  }
}

std::string missing_evidence(const Evidence& e) {
  std::string missing;
  auto add = [&](bool ok, const std::string& what) {
    if (!ok) missing += (missing.empty() ? "" : ", ") + what;
  };
  add(e.function, "implementing function (/// spec:)");
  add(e.analytic, "[analytic] test");
  add(e.property, "[property] test");
  add(e.vectors >= kMinVectorsPerId, "conformance vectors (" + std::to_string(e.vectors) + " < " + std::to_string(kMinVectorsPerId) + ")");
  return missing;
}

}  // namespace

CoverageReport coverage_of(const fs::path& root) {
  SpecIndex spec = read_spec(root / "spec");
  std::vector<Citation> code = read_code_citations(root / "src");
  std::vector<Citation> tests = read_test_citations(root / "tests");
  std::vector<Citation> vectors = read_vector_citations(root / "fixtures" / "vectors");
  for (auto* citations : {&code, &tests, &vectors}) make_relative(*citations, root);
  for (SpecEntry& e : spec.entries) e.where.file = fs::relative(e.where.file, root).string();
  for (auto& [id, where] : spec.errata_cited) where.file = fs::relative(where.file, root).string();

  CoverageReport report;
  std::set<std::string> known(spec.errata.begin(), spec.errata.end());
  std::map<std::string, Evidence> evidence;
  for (const SpecEntry& e : spec.entries) {
    if (!known.insert(e.id).second) report.problems.push_back(at(e.where) + ": " + e.id + " is defined twice");
  }
  for (const Citation& c : code) evidence[c.id].function |= c.implements;
  for (const Citation& c : tests) {
    evidence[c.id].analytic |= c.analytic;
    evidence[c.id].property |= c.property;
  }
  for (const Citation& c : vectors) ++evidence[c.id].vectors;

  check_known(code, known, "code", report.problems);
  check_known(tests, known, "a test", report.problems);
  check_known(vectors, known, "a vector", report.problems);
  for (const auto& [id, where] : spec.errata_cited) {
    if (!spec.errata.contains(id)) report.problems.push_back(at(where) + ": cites " + id + ", which spec/errata.md does not define");
  }
  if (spec.sections.empty()) report.problems.push_back((root / "spec").string() + ": no spec section files found");
  report.errata = static_cast<int>(spec.errata.size());
  report.planned_errata.assign(spec.planned_errata.begin(), spec.planned_errata.end());
  std::sort(report.planned_errata.begin(), report.planned_errata.end(), erratum_order);
  for (const std::string& id : spec.errata) {
    if (spec.planned_errata.contains(id)) continue;
    if (!evidence[id].analytic && !evidence[id].property) {
      report.problems.push_back("spec/errata.md: " + id + " has no test that pins it (tag [" + id + "])");
    }
  }

  for (const std::string& section : spec.sections) {
    SectionCoverage row{section};
    for (const SpecEntry& e : spec.entries) {
      if (e.section != section || is_erratum(e.id)) continue;
      ++row.ids;
      const Evidence& ev = evidence[e.id];
      if (e.planned) {
        ++row.planned;
        report.planned.push_back(e.id + " — " + e.title + " (" + at(e.where) + ")");
        continue;
      }
      row.with_function += ev.function;
      row.with_analytic += ev.analytic;
      row.with_property += ev.property;
      row.with_vectors += ev.vectors >= kMinVectorsPerId;
      if (const std::string missing = missing_evidence(ev); !missing.empty()) {
        report.problems.push_back(at(e.where) + ": " + e.id + " lacks " + missing);
      }
    }
    report.sections.push_back(row);
  }
  return report;
}

void print_coverage(const CoverageReport& report, std::ostream& out) {
  out << std::left << std::setw(26) << "section" << std::right << std::setw(5) << "ids" << std::setw(9) << "planned" << std::setw(10)
      << "function" << std::setw(10) << "analytic" << std::setw(10) << "property" << std::setw(10) << "vectors" << std::setw(11)
      << "coverage"
      << "\n";
  for (const SectionCoverage& s : report.sections) {
    const int active = s.ids - s.planned;
    const int evidence = s.with_function + s.with_analytic + s.with_property + s.with_vectors;
    const std::string coverage = active == 0 ? "planned" : std::to_string(100 * evidence / (4 * active)) + " %";
    out << std::left << std::setw(26) << s.section << std::right << std::setw(5) << s.ids << std::setw(9) << s.planned << std::setw(10)
        << fraction(s.with_function, active) << std::setw(10) << fraction(s.with_analytic, active) << std::setw(10)
        << fraction(s.with_property, active) << std::setw(10) << fraction(s.with_vectors, active) << std::setw(11) << coverage << "\n";
  }
  if (!report.planned.empty()) {
    out << "planned (" << report.planned.size() << ", specified, not implemented yet):\n";
    for (const std::string& p : report.planned) out << "  " << p << "\n";
  }
  out << "errata: " << report.errata << " defined, " << report.planned_errata.size() << " planned (pinned once their code exists)";
  for (std::size_t i = 0; i < report.planned_errata.size(); ++i) out << (i == 0 ? ": " : ", ") << report.planned_errata[i];
  out << "\n";
  if (report.problems.empty()) {
    out << "traceability: complete (every implemented ID has a function, an analytic test, a property test and >= " << kMinVectorsPerId
        << " vectors)\n";
  } else {
    out << "traceability: " << report.problems.size() << " problem(s)\n";
    for (const std::string& p : report.problems) out << "  " << p << "\n";
  }
}

}  // namespace fovx::trace
