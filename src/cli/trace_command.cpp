#include "fovx/cli/trace_command.hpp"

#include <algorithm>
#include <ostream>

#include "fovx/core/result_directory.hpp"
#include "fovx/trace/coverage.hpp"
#include "fovx/trace/id_dossier.hpp"
#include "fovx/trace/trace_site.hpp"

namespace fovx::cli {
namespace {

namespace fs = std::filesystem;
using namespace fovx::trace;

bool has_entry(const TraceSources& sources, const std::string& id) {
  const auto& entries = sources.spec.entries;
  return std::any_of(entries.begin(), entries.end(), [&](const SpecEntry& e) { return e.id == id; });
}

// The ID a query names: itself when the spec has it, else the EQ- entry of an equation number.
std::string entry_id_of(const TraceSources& sources, const std::string& query) {
  if (has_entry(sources, query)) return query;
  const auto number = equation_number_of(query);
  return number ? "EQ-" + *number : query;
}

int unknown_query(const TraceSources& sources, const std::string& query, std::ostream& err) {
  err << "fovx trace: " << (sources.root / "spec").string() << " defines no entry '" << query << "'";
  if (const auto number = equation_number_of(query)) {
    err << " (eq. " << *number << " has no entry of its own";
    const std::vector<SeedLine> printed = seed_lines_printing(sources.seed_lines, *number);
    if (!printed.empty()) err << "; the seed prints it at line " << printed.front().line;
    for (const std::string& e : errata_naming_equation(sources.errata, *number)) err << "; see " << e;
    err << ")";
  }
  err << "\n";
  return 2;
}

}  // namespace

fs::path default_seed_file(const fs::path& root) { return root / ".." / "shared" / "seed" / "000_512325ba376726f9.txt"; }

int run_trace(const TraceRequest& request, std::ostream& out, std::ostream& err) {
  if (request.query.empty() && request.html_dir.empty()) {
    const CoverageReport report = coverage_of(request.root);
    print_coverage(report, out);
    return report.problems.empty() ? 0 : 1;
  }
  const fs::path seed = request.seed.empty() ? default_seed_file(request.root) : request.seed;
  if (!request.seed.empty() && !fs::is_regular_file(seed)) {
    err << "fovx trace: --seed " << seed.string() << " is not a readable file\n";
    return 2;
  }
  if (!request.html_dir.empty()) check_result_directory(request.html_dir, marked_result_kind("fovx trace --html"));
  const TraceSources sources = read_trace_sources(request.root, seed);
  if (!request.html_dir.empty()) {
    SiteSummary site{};
    write_result_directory(request.html_dir, marked_result_kind("fovx trace --html"),
                           [&](const fs::path& dir) { site = write_trace_site(sources, dir); });
    out << "wrote " << (request.html_dir / "index.html").string() << ": " << site.id_pages << " ID pages, " << site.errata << " errata"
        << (sources.seed_file.empty() ? " (no seed text: the printed equations are left out; --seed FILE)" : "")
        << "; traceability: " << (site.problems == 0 ? "complete" : std::to_string(site.problems) + " problem(s)") << "\n";
    return site.problems == 0 ? 0 : 1;
  }
  const auto dossier = id_dossier(sources, entry_id_of(sources, request.query));
  if (!dossier) return unknown_query(sources, request.query, err);
  print_dossier(*dossier, request.root, out);
  return dossier->missing.empty() ? 0 : 1;
}

}  // namespace fovx::cli
