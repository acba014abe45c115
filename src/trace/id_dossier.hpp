#pragma once
// spec: spec/README.md — `fovx trace ID`: everything the project holds on one spec ID, found in the spec,
// the code, the tests and the vectors themselves (their tags and doc comments), for an auditor to follow
// from a printed equation to the evidence in one screen.

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "fovx/trace/spec_index.hpp"

namespace fovx::trace {

struct FunctionSite {
  Location where;         ///< the "/// spec:" line
  std::string signature;  ///< the declaration after it, on one line
};

struct TestSite {
  Location where;
  std::string title;
  std::string kind;  ///< "analytic", "property", "analytic, property" or "other"
};

struct VectorFileSummary {
  std::string file;
  int vectors = 0;        ///< of this ID
  int error_vectors = 0;  ///< of those, the ones that must be rejected
  std::string source;     ///< the header's "source": how the expected values were made
  double largest_tolerance = 0.0;
  std::string largest_tolerance_why;
};

/// One line of the dissertation's text that prints an equation's number.
struct SeedLine {
  int line = 0;
  std::string text;
};

struct IdDossier {
  SpecEntry entry;
  std::string section_reference;       ///< the section file's "Dissertation §…" line
  std::vector<std::string> spec_text;  ///< the entry's lines up to the next heading
  std::vector<SeedLine> printed;       ///< EQ- entries: the seed's lines that print the number
  std::vector<std::string> errata;     ///< "ERR-x — title" of every erratum the entry cites or that names the ID
  std::vector<FunctionSite> functions;
  std::vector<TestSite> tests;
  std::vector<VectorFileSummary> vectors;
  std::string eval_call;             ///< a `fovx eval` call with the shortest value vector's inputs
  Location eval_vector;              ///< that vector's file and line
  std::vector<std::string> missing;  ///< what traceability lacks: empty when complete
};

/// One erratum of spec/errata.md: its heading's ID and title and its lines up to the next heading.
struct ErratumText {
  std::string id;
  std::string title;
  std::vector<std::string> lines;
};

/// One conformance vector, as much of it as a dossier shows.
struct VectorRecord {
  std::string id;
  int line = 0;
  bool error = false;   ///< must be rejected
  std::string in_json;  ///< its inputs, compact
  double largest_tolerance = 0.0;
  std::string tolerance_why;
};

struct VectorFileRecords {
  std::string file;
  std::string source;  ///< the header's "source"
  std::vector<VectorRecord> vectors;
};

/// Everything the dossiers are made from, read once: root's spec/, src/, tests/, fixtures/vectors/ and,
/// when the file exists, the dissertation's text (seed).
struct TraceSources {
  std::filesystem::path root;
  SpecIndex spec;
  std::vector<ErratumText> errata;
  std::vector<Citation> code;
  std::vector<Citation> tests;
  std::vector<VectorFileRecords> vectors;
  std::filesystem::path seed_file;  ///< empty when there is none
  std::vector<std::string> seed_lines;
};

TraceSources read_trace_sources(const std::filesystem::path& root, const std::filesystem::path& seed_file = {});

/// The dossier of id (an EQ- or ALG- ID); nullopt when spec/ defines no such entry.
std::optional<IdDossier> id_dossier(const TraceSources& sources, const std::string& id);
std::optional<IdDossier> id_dossier(const std::filesystem::path& root, const std::string& id);

/// The equation number a query names in a form the dissertation or a reader writes it: "2.20", "(2.20)",
/// "\tag{4.13}", "eq. 4.13", "EQ-4.13"; nullopt for anything else.
std::optional<std::string> equation_number_of(const std::string& query);

/// "ERR-x — title" of the errata whose title or text names the equation number (4.15 in "equation 4.15",
/// not in 4.150 or 14.15).
std::vector<std::string> errata_naming_equation(const std::vector<ErratumText>& errata, const std::string& number);

/// The lines of the seed text that print equation `number` as "(2.20)" or "\tag{4.13}", display
/// equations ("$$") first.
std::vector<SeedLine> seed_lines_printing(const std::vector<std::string>& seed_lines, const std::string& number);

/// The call that re-runs the ID's vectors, paths relative to root.
std::string conform_command(const IdDossier& dossier, const std::filesystem::path& root);

/// The dossier on one screen, paths relative to root.
void print_dossier(const IdDossier& dossier, const std::filesystem::path& root, std::ostream& out);

}  // namespace fovx::trace
