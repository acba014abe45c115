#pragma once
// spec: spec/README.md — reading the traceability facts out of spec/, src/, tests/ and fixtures/vectors/.
// The formats are fixed in spec/README.md: entry headings "### EQ-2.4 …", "Status: planned" lines,
// "/// spec: EQ-2.4" doc comments, Catch2 tags "[EQ-2.4][analytic]" and the vectors' "id" field.

#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace fovx::trace {

/// Where an ID was written.
struct Location {
  std::string file;
  int line = 0;
};

struct SpecEntry {
  std::string id;
  std::string section;  ///< the spec file's stem, e.g. "2.2-frames"
  bool planned = false;
  Location where;
  std::string title;  ///< the heading after the ID, e.g. "pose extrapolation to the measurement time"
};

struct SpecIndex {
  std::vector<std::string> sections;  ///< in file-name order
  std::vector<SpecEntry> entries;
  std::set<std::string> errata;                                ///< ERR IDs defined in spec/errata.md
  std::set<std::string> planned_errata;                        ///< of those, the ones marked "Status: planned" (code not yet written)
  std::vector<std::pair<std::string, Location>> errata_cited;  ///< ERR IDs cited by spec entries
};

/// An ID cited by code, a test or a vector.
struct Citation {
  std::string id;
  Location where;
  bool analytic = false;    ///< tests only: the test case carries [analytic]
  bool property = false;    ///< tests only: the test case carries [property]
  bool implements = false;  ///< code only: a "/// spec:" doc comment (not a header's "// spec:" line)
};

/// A text file's lines (none when it cannot be read).
std::vector<std::string> lines_of(const std::filesystem::path& file);

SpecIndex read_spec(const std::filesystem::path& spec_dir);
std::vector<Citation> read_code_citations(const std::filesystem::path& src_dir);
std::vector<Citation> read_test_citations(const std::filesystem::path& tests_dir);
std::vector<Citation> read_vector_citations(const std::filesystem::path& vectors_dir);

}  // namespace fovx::trace
