// Reading a dataset row by row (ReadOptions::receivers, what fovx map streams on): the receivers see
// exactly the rows that the whole read holds, in their order, with the navigation read before the
// first scan, and the check reports the same problems, on a clean and on a damaged dataset.
#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "fovx/dataset/dataset_reader.hpp"
#include "support/meadow40.hpp"

namespace {

namespace fs = std::filesystem;
using namespace fovx;
using namespace fovx::dataset;

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

bool same_beam(const BeamTruth& a, const BeamTruth& b) {
  return a.scan == b.scan && a.beam == b.beam && a.t_s == b.t_s && a.pose_b.t_o_b_m == b.pose_b.t_o_b_m &&
         a.pose_b.euler.phi_rad == b.pose_b.euler.phi_rad && a.pose_b.euler.theta_rad == b.pose_b.euler.theta_rad &&
         a.pose_b.euler.psi_rad == b.pose_b.euler.psi_rad && std::memcmp(&a.true_range_m, &b.true_range_m, sizeof(double)) == 0;
}

struct ReceivedRows {
  std::vector<NavigationRecord> navigation;
  std::vector<LaserScan> scans;
  std::vector<BeamTruth> beams;
  std::size_t navigation_at_first_scan = 0;
};

bool same_solution(const NavigationRecord& a, const NavigationRecord& b) {
  return a.t_publish_s == b.t_publish_s && a.solution.t_nav_s == b.solution.t_nav_s && a.solution.t_o_b_m == b.solution.t_o_b_m &&
         a.solution.v_o_b_m_s == b.solution.v_o_b_m_s && a.solution.a_o_b_m_s2 == b.solution.a_o_b_m_s2 &&
         a.solution.euler.psi_rad == b.solution.euler.psi_rad && a.solution.euler_rates.psi_rad_s == b.solution.euler_rates.psi_rad_s;
}

// The read with receivers: what it kept in the Dataset, and what the receivers were handed.
Dataset read_with_receivers(const fs::path& dir, DatasetReport& report, ReceivedRows& rows) {
  ReadOptions options;
  options.receivers.navigation = [&](const Dataset&, const NavigationRecord& r) { rows.navigation.push_back(r); };
  options.receivers.scan = [&](const Dataset&, LaserScan&& scan) {
    if (rows.scans.empty()) rows.navigation_at_first_scan = rows.navigation.size();
    rows.scans.push_back(std::move(scan));
  };
  options.receivers.beam_truth = [&](const Dataset&, const Truth&, const BeamTruth& beam) { rows.beams.push_back(beam); };
  return read_dataset(dir, report, options);
}

void check_same_rows(const fs::path& dir) {
  DatasetReport whole_report, report;
  const Dataset whole = read_dataset(dir, whole_report);
  ReceivedRows rows;
  const Dataset kept = read_with_receivers(dir, report, rows);
  CHECK(report.problems == whole_report.problems);
  CHECK(report.skipped_rows == whole_report.skipped_rows);
  CHECK(report.readings.valid == whole_report.readings.valid);
  CHECK(rows.navigation_at_first_scan == whole.navigation.size());
  CHECK(kept.navigation.empty());
  REQUIRE(rows.navigation.size() == whole.navigation.size());
  for (std::size_t k = 0; k < whole.navigation.size(); ++k) CHECK(same_solution(rows.navigation[k], whole.navigation[k]));
  REQUIRE(rows.scans.size() == whole.scans.size());
  REQUIRE(kept.scans.size() == whole.scans.size());
  for (std::size_t k = 0; k < whole.scans.size(); ++k) {
    INFO("scan " << k);
    CHECK(rows.scans[k].index == whole.scans[k].index);
    CHECK(rows.scans[k].t_start_s == whole.scans[k].t_start_s);
    CHECK(same_bits(rows.scans[k].ranges_m, whole.scans[k].ranges_m));
    CHECK(same_bits(rows.scans[k].intensities, whole.scans[k].intensities));
    CHECK(kept.scans[k].index == whole.scans[k].index);
    CHECK(kept.scans[k].t_start_s == whole.scans[k].t_start_s);
    CHECK(kept.scans[k].beam_dt_s == whole.scans[k].beam_dt_s);
    CHECK(kept.scans[k].ranges_m.empty());
  }
  REQUIRE(whole.truth);
  REQUIRE(kept.truth);
  CHECK(kept.truth->beams.empty());
  CHECK(kept.truth->exposures.size() == whole.truth->exposures.size());
  REQUIRE(rows.beams.size() == whole.truth->beams.size());
  std::size_t different = 0;
  for (std::size_t k = 0; k < rows.beams.size(); ++k) different += same_beam(rows.beams[k], whole.truth->beams[k]) ? 0U : 1U;
  CHECK(different == 0);
}

// Replaces cell `column` of the `row`-th row below the header (comment lines not counted) with text.
void damage_cell(const fs::path& file, int row, std::size_t column, const std::string& text) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  in.close();
  int rows_seen = -1;  // the header is row −1
  for (std::string& line : lines) {
    if (line.empty() || line[0] == '#') continue;
    if (rows_seen++ != row) continue;
    std::vector<std::string> cells;
    std::stringstream cells_in(line);
    for (std::string cell; std::getline(cells_in, cell, ',');) cells.push_back(cell);
    REQUIRE(column < cells.size());
    cells[column] = text;
    line.clear();
    for (std::size_t c = 0; c < cells.size(); ++c) line += (c ? "," : "") + cells[c];
    break;
  }
  REQUIRE(rows_seen > row);
  std::ofstream out(file);
  for (const std::string& line : lines) out << line << "\n";
}

}  // namespace

TEST_CASE("receivers get every row the whole read holds, in order, the navigation read before the first scan", "[dataset][analytic]") {
  check_same_rows(test::meadow_40_directory());
}

TEST_CASE("receivers of a damaged dataset get the rows the whole read keeps, and the check reports the same", "[dataset][analytic]") {
  const fs::path dir = fs::temp_directory_path() / ("fovx_receivers_damaged_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::copy(test::meadow_40_directory(), dir, fs::copy_options::recursive);
  SECTION("a bad reading and a bad beam pose") {
    damage_cell(dir / files::scans, 5, 10, "x");
    damage_cell(dir / files::truth_beams, 2000, 2, "x");
  }
  SECTION("a navigation solution that goes back in time") { damage_cell(dir / files::navigation, 30, 0, "0.5"); }
  SECTION("a scan out of time order") { damage_cell(dir / files::scans, 7, 1, "0.001"); }
  SECTION("a truth row naming the wrong beam (the order check, which needs the scans' indices)") {
    damage_cell(dir / files::truth_beams, 3000, 1, "5");
  }
  DatasetReport report;
  read_dataset(dir, report);
  CHECK(report.skipped_rows >= 1);
  check_same_rows(dir);
  fs::remove_all(dir);
}
