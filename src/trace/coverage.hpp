#pragma once
// spec: spec/README.md — the coverage table of `fovx trace` and the traceability ctest.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace fovx::trace {

/// Conformance vectors an implemented spec ID needs at the least.
inline constexpr int kMinVectorsPerId = 3;

struct SectionCoverage {
  std::string section;
  int ids = 0;
  int planned = 0;
  int with_function = 0;
  int with_analytic = 0;
  int with_property = 0;
  int with_vectors = 0;
};

struct CoverageReport {
  std::vector<SectionCoverage> sections;
  std::vector<std::string> planned;         ///< "ID — title (file:line)" of every planned entry, in spec order
  std::vector<std::string> planned_errata;  ///< errata whose code does not exist yet (their pins are not checked)
  int errata = 0;
  std::vector<std::string> problems;  ///< each one fails the check; empty means traceable
};

/// Reads root/spec, root/src, root/tests and root/fixtures/vectors and cross-checks them.
CoverageReport coverage_of(const std::filesystem::path& root);

/// The table, one row per spec section, the planned entries and errata, then every problem.
void print_coverage(const CoverageReport& report, std::ostream& out);

}  // namespace fovx::trace
