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
#include <unistd.h>

#include "dataset/dataset_reader.hpp"
#include "map/dataset_rays.hpp"
#include "map/free_marking_approaches.hpp"
#include "sim/simulation.hpp"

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
    const fs::path dir = fs::temp_directory_path() / ("fovx_map_fixtures_test_" + std::to_string(getpid()));
    fs::remove_all(dir);
    sim::SimulationOptions options;
    options.max_scans = 40;
    sim::simulate_dataset(sim::prepared_scenario(sim::load_scenario(FOVX_SOURCE_DIR "/fixtures/scenarios/meadow.json"), options),
                          options, dir);
    dataset::DatasetReport report;
    const dataset::Dataset data = dataset::read_dataset(dir, report);
    REQUIRE(report.ok());
    RayCounts counts;
    auto scans = dataset_scan_rays(data, counts);
    fs::remove_all(dir);
    return scans;
  }();
  return rays;
}

}  // namespace

TEST_CASE("laser-only maps of every preset are the committed fixtures, byte for byte", "[map][analytic]") {
  const auto& scans = meadow_40_rays();
  REQUIRE(scans.size() == 40);
  for (const std::string& preset : approach_preset_names()) {
    FreeMarkingMapper mapper(0.5, approach_preset(preset), inverse_model_presets::laser_hit_p08());
    for (const ScanRays& scan : scans) mapper.add_scan(scan);
    const auto map = mapper.map_at_resolution();
    std::ostringstream bt, ot;
    REQUIRE(map->writeBinaryConst(bt));
    REQUIRE(map->write(ot));
    const fs::path fixtures = FOVX_SOURCE_DIR "/fixtures/maps";
    INFO("preset " << preset);
    CHECK(bt.str() == file_bytes(fixtures / ("meadow40_" + preset + ".bt")));
#ifdef FOVX_RELEASE_ROUNDING
    CHECK(ot.str() == file_bytes(fixtures / ("meadow40_" + preset + ".ot")));
#endif
  }
}
