#pragma once
// spec: spec/README.md — `fovx trace --html DIR`: the whole trace as a static, self-contained site for an
// auditor: the coverage table and a search by ID or by the dissertation's equation number (index.html),
// one page per ID with its dossier and the source lines of its functions and tests (id/ID.html), and
// the errata with links both ways (errata.html). No page loads anything from outside the site.

#include <filesystem>
#include <string>
#include <vector>

#include "fovx/trace/id_dossier.hpp"

namespace fovx::trace {

/// One numbered source line.
struct SourceLine {
  int line = 0;
  std::string text;
};

/// The lines of the C++ construct that starts at or below first_line: a comment block above it is
/// included, the construct ends at the ';' or the closing brace of its first '{' (strings, characters
/// and comments do not count), and at most max_lines are returned.
std::vector<SourceLine> source_excerpt(const std::vector<std::string>& file_lines, int first_line, int max_lines);

struct SiteSummary {
  int id_pages = 0;
  int errata = 0;
  int problems = 0;  ///< of the coverage check; 0 when traceable
};

/// Writes the site into dir (created when missing); the coverage is that of sources.root.
SiteSummary write_trace_site(const TraceSources& sources, const std::filesystem::path& dir);

}  // namespace fovx::trace
