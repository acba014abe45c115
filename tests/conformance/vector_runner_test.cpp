// The conformance runner itself: it must pass good vectors, and report bad ones with file and line.
#include <catch2/catch.hpp>
#include <sstream>

#include "conformance/registry.hpp"
#include "conformance/vector_runner.hpp"
#include "core/invalid_argument.hpp"

using namespace fovx::conformance;

namespace {

const std::filesystem::path kData = FOVX_TEST_DATA_DIR;

}  // namespace

TEST_CASE("good vectors pass and the last line counts them", "[conformance]") {
  std::ostringstream out;
  const ConformanceCounts counts = run_vector_files({kData / "vectors-good"}, out);
  INFO(out.str());
  CHECK(counts.passed == 3);
  CHECK(counts.failed == 0);
  CHECK(out.str().ends_with("\n3 passed, 0 failed\n"));
}

TEST_CASE("conform with --id runs only that ID's vectors, and finding none is a failure", "[conformance]") {
  std::ostringstream out;
  const ConformanceCounts counts = run_vector_files({kData / "vectors-good"}, out, "EQ-2.4");
  INFO(out.str());
  CHECK(counts.passed == 2);
  CHECK(counts.failed == 0);
  std::ostringstream none;
  CHECK(run_vector_files({kData / "vectors-good"}, none, "EQ-9.9").failed == 1);
  CHECK(none.str().find("no vector of EQ-9.9 in these files") != std::string::npos);
}

TEST_CASE("wrong, malformed and header-less vectors fail with file and line", "[conformance]") {
  std::ostringstream out;
  const ConformanceCounts counts = run_vector_files({kData / "vectors-bad" / "mixed.jsonl"}, out);
  const std::string report = out.str();
  INFO(report);
  CHECK(counts.passed == 1);
  CHECK(counts.failed == 7);
  CHECK(report.find("mixed.jsonl:3: FAIL EQ-2.5: out.T_b_from_s[0][3]") != std::string::npos);
  CHECK(report.find("mixed.jsonl:4: malformed vector") != std::string::npos);
  CHECK(report.find("mixed.jsonl:5: malformed vector: 'tol' must say 'why'") != std::string::npos);
  CHECK(report.find("mixed.jsonl:6: FAIL unknown spec ID 'EQ-9.99'") != std::string::npos);
  CHECK(report.find("mixed.jsonl:7: FAIL EQ-2.4: expected rejection of argument 'phi_rad'") != std::string::npos);
  CHECK(report.find("mixed.jsonl:8: FAIL unexpected input 'extra'") != std::string::npos);
  // An empty 'out' compared nothing and passed.
  CHECK(report.find("mixed.jsonl:9: malformed vector: 'out' must name at least one output") != std::string::npos);
  std::ostringstream no_header;
  CHECK(run_vector_files({kData / "vectors-bad" / "no_header.jsonl"}, no_header).failed == 1);
  CHECK(no_header.str().find("no_header.jsonl:1: malformed vector: the first line must be") != std::string::npos);
  // A file of a header alone passed with "0 passed, 0 failed".
  std::ostringstream header_only;
  CHECK(run_vector_files({kData / "vectors-bad" / "header_only.jsonl"}, header_only).failed == 1);
  CHECK(header_only.str().find("header_only.jsonl: holds a header but no vector") != std::string::npos);
}

TEST_CASE("evaluate rejects unknown IDs, missing and extra inputs, and names rejected values", "[conformance]") {
  const nlohmann::json angles = {{"phi_rad", 0.0}, {"theta_rad", 0.0}, {"psi_rad", 0.0}};
  CHECK_THROWS_AS(evaluate("EQ-0.0", angles), ProtocolError);
  CHECK_THROWS_WITH(evaluate("EQ-2.4", {{"phi_rad", 0.0}}), "missing input 'theta_rad'");
  nlohmann::json extra = angles;
  extra["chi_rad"] = 1.0;
  CHECK_THROWS_WITH(evaluate("EQ-2.4", extra), "unexpected input 'chi_rad'");
  nlohmann::json nan = angles;
  nan["psi_rad"] = "NaN";
  try {
    evaluate("EQ-2.4", nan);
    FAIL("no exception");
  } catch (const fovx::InvalidArgument& e) {
    CHECK(e.argument() == "psi_rad");
  }
  CHECK(evaluate("EQ-2.4", angles)["R_b_from_s"] == nlohmann::json({{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}));
}

TEST_CASE("an answer that overflows is refused naming every input, never written as null", "[conformance][bad-input]") {
  // A 3 rad beam at 1e308 m is 2·tan(1.5)·1e308 ≈ 2.8e309 wide, beyond the largest double; before, the
  // answer was {"beam_diameter_m": null}, which a reader takes for an absent value.
  const nlohmann::json inputs = {{"divergence_full_angle_rad", 3.0}, {"range_m", 1e308}};
  try {
    evaluate("EQ-2.15", inputs);
    FAIL("no exception");
  } catch (const fovx::InvalidArgument& e) {
    CHECK(e.argument() == "divergence_full_angle_rad, range_m");
    CHECK(std::string(e.what()).find("beam_diameter_m") != std::string::npos);
  }
  CHECK(evaluate("EQ-2.15", {{"divergence_full_angle_rad", 0.02}, {"range_m", 30.0}})["beam_diameter_m"].is_number());
}
