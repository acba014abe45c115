// The conformance runner itself: it must pass good vectors, and report bad ones with file and line.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "fovx/conformance/registry.hpp"
#include "fovx/conformance/vector_runner.hpp"
#include "fovx/core/invalid_argument.hpp"

using namespace fovx::conformance;

namespace {

const std::filesystem::path kData = FOVX_TEST_DATA_DIR;

}  // namespace

TEST_CASE("good vectors pass and the last line counts them", "[conformance]") {
  std::ostringstream out;
  const ConformanceCounts counts = run_vector_files({kData / "vectors-good"}, out);
  INFO(out.str());
  CHECK(counts.passed == 4);
  CHECK(counts.failed == 0);
  CHECK(out.str().ends_with("\n4 passed, 0 failed\n"));
}

TEST_CASE("conform with --id runs only that ID's vectors, and finding none is a failure", "[conformance]") {
  std::ostringstream out;
  const ConformanceCounts counts = run_vector_files({kData / "vectors-good"}, out, "EQ-2.4");
  INFO(out.str());
  CHECK(counts.passed == 3);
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
  CHECK(counts.failed == 8);
  CHECK(report.find("mixed.jsonl:3: FAIL EQ-2.5: out.T_b_from_s[0][3]") != std::string::npos);
  CHECK(report.find("mixed.jsonl:4: malformed vector") != std::string::npos);
  CHECK(report.find("mixed.jsonl:5: malformed vector: 'tol' must say 'why'") != std::string::npos);
  CHECK(report.find("mixed.jsonl:6: FAIL unknown spec ID 'EQ-9.99'") != std::string::npos);
  CHECK(report.find("mixed.jsonl:7: FAIL EQ-2.4: expected rejection of argument 'phi_rad'") != std::string::npos);
  CHECK(report.find("mixed.jsonl:8: FAIL unexpected input 'extra'") != std::string::npos);
  // An empty 'out' compared nothing and passed.
  CHECK(report.find("mixed.jsonl:9: malformed vector: 'out' must name at least one output") != std::string::npos);
  CHECK(report.find("mixed.jsonl:10: malformed vector: 'error_kind' must be 'domain' or 'limit'") != std::string::npos);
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

TEST_CASE("ALG-pseudo-measurements evaluates at most 65536 columns and names width_px beyond", "[conformance][bad-input]") {
  // Fuzz finding of eval: width_px = 332606220 with a spot of 2.5e10 m covering every column ran for 39 s
  // and took more than 4 GB; the answer holds one seed per column the spots cover.
  const auto inputs = [](int width_px) {
    const nlohmann::json far_spot = {{"q_px", {100.5, 7.0}}, {"range_m", 2.5e10}, {"z_c_m", 3.0}};
    return nlohmann::json{
        {"tail", {far_spot}}, {"divergence_full_angle_rad", 1.0}, {"focal_length_px", 290.0}, {"width_px", width_px}, {"height_px", 240}};
  };
  CHECK(evaluate("ALG-pseudo-measurements", inputs(65536))["seeds"].size() == 65536);
  try {
    evaluate("ALG-pseudo-measurements", inputs(65537));
    FAIL("no exception");
  } catch (const fovx::InvalidArgument& e) {
    CHECK(e.argument() == "width_px");
    CHECK(std::string(e.what()).find("65537") != std::string::npos);
  }
}

TEST_CASE("ALG-approximated-points evaluates a grid of at most 5e5 = side^2 x (1 + polygons) and names step and polygons beyond",
          "[conformance][bad-input]") {
  // A 64 × 48 camera at f = 100 px, c = (31.5, 23.5): the farthest border of the pixel areas is 32 px away,
  // so the grid's bound is ⌈atan(0.32)/Δ_s⌉ + 1 a side (ALG-approximated-points).
  const auto inputs = [](double grid_steps, int polygons) {
    const nlohmann::json wall = {{"plane_centroid_m", {0.0, 0.0, 10.0}},
                                 {"plane_normal", {0.0, 0.0, -1.0}},
                                 {"corners_ideal_px", {10.0, 10.0, 20.0, 10.0, 20.0, 20.0, 10.0, 20.0}}};
    return nlohmann::json{{"width_px", 64},
                          {"height_px", 48},
                          {"fx_px", 100.0},
                          {"fy_px", 100.0},
                          {"cx_px", 31.5},
                          {"cy_px", 23.5},
                          {"polygons", std::vector<nlohmann::json>(static_cast<std::size_t>(polygons), wall)},
                          {"step_rad", std::atan(0.32) / grid_steps},
                          {"grazing_angle_rad", 0.03},
                          {"max_range_m", 30.0},
                          {"T_o_from_c", {{1.0, 0.0, 0.0, 0.0}, {0.0, 1.0, 0.0, 0.0}, {0.0, 0.0, 1.0, 0.0}, {0.0, 0.0, 0.0, 1.0}}}};
  };
  const auto rejection = [](const nlohmann::json& in) -> std::string {
    try {
      evaluate("ALG-approximated-points", in);
    } catch (const fovx::InvalidArgument& e) {
      return e.argument();
    }
    return "accepted";
  };
  // No polygon: 707² = 499 849 directions pass, 709² = 502 681 do not; one polygon: 499², not 501².
  CHECK(rejection(inputs(351.5, 0)) == "accepted");
  CHECK(rejection(inputs(352.5, 0)) == "parameters.step_rad, polygons");
  CHECK(rejection(inputs(247.5, 1)) == "accepted");
  CHECK(rejection(inputs(248.5, 1)) == "parameters.step_rad, polygons");
}
