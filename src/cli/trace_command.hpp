#pragma once
// `fovx trace`: the coverage table; `fovx trace ID` one ID's dossier (an EQ- or ALG- ID, or an equation
// number as the dissertation prints it); `fovx trace --html DIR` the whole trace as a site
// (docs/auditing.md).

#include <filesystem>
#include <iosfwd>
#include <string>

namespace fovx::cli {

struct TraceRequest {
  std::filesystem::path root;
  std::string query;               ///< empty: the coverage table
  std::filesystem::path html_dir;  ///< non-empty: write the site
  std::filesystem::path seed;      ///< the dissertation's text; empty: root/../shared/seed/… when it exists
};

/// The seed text beside a checkout, where the project's documents name it.
std::filesystem::path default_seed_file(const std::filesystem::path& root);

/// Returns 0; 1 when traceability is incomplete (of the ID, or anywhere for the table and the site);
/// 2 for a query that names no spec entry.
int run_trace(const TraceRequest& request, std::ostream& out, std::ostream& err);

}  // namespace fovx::cli
