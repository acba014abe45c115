// Laser-only mapping pinned byte for byte: the first 40 scans of meadow, mapped with every preset of
// Table 3.1, must give the .bt and .ot files that the mapping code wrote before the map owner existed
// (fixtures/maps/, written by tools/fixtures/make-map-fixtures with the release build). A change here is a
// change of the maps. The sanitizer build (-O1) rounds some doubles differently; B's many reinsertions
// from one origin then move one cell's log-odds in each B map (its occupancy stays), so there only the
// .bt files are compared.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/map/free_marking_approaches.hpp"
#include "fovx/map/map_measures.hpp"
#include "fovx/pipeline/dataset_mapping.hpp"
#include "fovx/pipeline/dataset_rays.hpp"
#include "support/meadow40.hpp"

namespace {

namespace fs = std::filesystem;
using namespace fovx;

std::string file_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  REQUIRE(in);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

const std::vector<ScanRays>& meadow_40_rays() {
  static const std::vector<ScanRays> rays = [] {
    dataset::DatasetReport report;
    const dataset::Dataset data = dataset::read_dataset(test::meadow_40_directory(), report);
    REQUIRE(report.ok());
    RayCounts counts;
    return dataset_scan_rays(data, counts);
  }();
  return rays;
}

// The map's .bt (and in the release build its .ot) against the committed fixture of preset.
void check_against_fixture(const octomap::OcTree& map, const std::string& preset) {
  std::ostringstream bt, ot;
  REQUIRE(map.writeBinaryConst(bt));
  REQUIRE(map.write(ot));
  const fs::path fixtures = FOVX_SOURCE_DIR "/fixtures/maps";
  INFO("preset " << preset);
  CHECK(bt.str() == file_bytes(fixtures / ("meadow40_" + preset + ".bt")));
#ifdef FOVX_RELEASE_ROUNDING
  CHECK(ot.str() == file_bytes(fixtures / ("meadow40_" + preset + ".ot")));
#endif
}

}  // namespace

TEST_CASE("laser-only maps of every preset are the committed fixtures, byte for byte", "[map][analytic]") {
  const auto& scans = meadow_40_rays();
  REQUIRE(scans.size() == 40);
  for (const std::string& preset : approach_preset_names()) {
    FreeMarkingMapper mapper(0.5, approach_preset(preset), inverse_model_presets::laser_hit_p08());
    for (const ScanRays& scan : scans) mapper.add_scan(scan);
    check_against_fixture(*mapper.map_at_resolution(), preset);
  }
}

// fovx map's path: each scan mapped as its row is read, the truth's cells gathered row by row.
TEST_CASE("a dataset mapped while it is read gives every preset's fixture and the holes of its whole truth", "[map][analytic]") {
  dataset::DatasetReport whole_report;
  const dataset::Dataset whole = dataset::read_dataset(test::meadow_40_directory(), whole_report);
  REQUIRE(whole_report.ok());
  RayCounts whole_counts;
  const auto scans = dataset_scan_rays(whole, whole_counts);
  const std::vector<Vec3> truth_o = true_hit_points_o(whole);
  REQUIRE(truth_o.size() > 1000);
  for (const std::string& preset : approach_preset_names()) {
    dataset::DatasetReport report;
    long long scans_told = 0;
    const MappedDataset mapped = map_dataset_while_reading(
        test::meadow_40_directory(), DatasetMappingParameters{0.5, approach_preset(preset), inverse_model_presets::laser_hit_p08(), true},
        report, [&](long long n) { CHECK(n == ++scans_told); });
    INFO("preset " << preset);
    CHECK(report.ok());
    CHECK(scans_told == 40);
    REQUIRE(mapped.map);
    check_against_fixture(*mapped.map, preset);
    CHECK(mapped.statistics.scans == 40);
    CHECK(mapped.rays.used == whole_counts.used);
    CHECK(mapped.rays.no_echo == whole_counts.no_echo);
    CHECK(mapped.data_duration_s == whole.scans.back().t_start_s - whole.scans.front().t_start_s + whole.manifest.laser.scan_period_s);
    const HoleCounts holes = hole_counts(*mapped.map, truth_o);
    REQUIRE(mapped.holes);
    CHECK(mapped.holes->surface_cells == holes.surface_cells);
    CHECK(mapped.holes->holes == holes.holes);
  }
}
