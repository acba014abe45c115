#pragma once
// spec: spec/README.md — `fovx trace ID`: everything the project holds on one spec ID, found in the spec,
// the code, the tests and the vectors themselves (their tags and doc comments), for an auditor to follow
// from a printed equation to the evidence in one screen.

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "trace/spec_index.hpp"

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
  int vectors = 0;         ///< of this ID
  int error_vectors = 0;   ///< of those, the ones that must be rejected
  std::string source;      ///< the header's "source": how the expected values were made
  double largest_tolerance = 0.0;
  std::string largest_tolerance_why;
};

struct IdDossier {
  SpecEntry entry;
  std::string section_reference;             ///< the section file's "Dissertation §…" line
  std::vector<std::string> spec_text;        ///< the entry's lines up to the next heading
  std::vector<std::string> errata;           ///< "ERR-x — title" of every erratum the entry cites or that names the ID
  std::vector<FunctionSite> functions;
  std::vector<TestSite> tests;
  std::vector<VectorFileSummary> vectors;
  std::string eval_call;                     ///< a `fovx eval` call with the first value vector's inputs
  std::vector<std::string> missing;          ///< what traceability lacks: empty when complete
};

/// The dossier of id (an EQ- or ALG- ID) from root's spec/, src/, tests/ and fixtures/vectors/; nullopt
/// when spec/ defines no such entry.
std::optional<IdDossier> id_dossier(const std::filesystem::path& root, const std::string& id);

/// The dossier on one screen, paths relative to root.
void print_dossier(const IdDossier& dossier, const std::filesystem::path& root, std::ostream& out);

}  // namespace fovx::trace
