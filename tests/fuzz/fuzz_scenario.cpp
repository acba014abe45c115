// Fuzz target scenario: a scenario file as `fovx simulate` reads it, with the sampling times and the
// target views it implies (what decides how long a simulation runs), within the limits on products.
#include "fovx/core/random.hpp"
#include "fovx/sim/scenario.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file = fovx::fuzz::scratch_directory() / "scenario.json";
  fovx::fuzz::write_input(file, data, size);
  fovx::fuzz::expecting_only_fovx_errors([&] {
    fovx::sim::Scenario scenario = fovx::sim::load_scenario(file);
    fovx::Rng rng(scenario.seed);
    fovx::sim::resolve_target_views(scenario, rng);
    const std::size_t scans = fovx::sim::scan_start_times(scenario).size();
    const std::size_t frames = fovx::sim::exposure_times(scenario).size();
    // A file the loader accepts asks for no more than its limits on products (one scan or frame of
    // rounding aside).
    const double beams = static_cast<double>(scans) * scenario.laser.beam_count;
    const double pixels = static_cast<double>(frames) * scenario.camera.width_px * scenario.camera.height_px;
    if (beams > fovx::sim::kMaxBeams + scenario.laser.beam_count) __builtin_trap();
    if (pixels > fovx::sim::kMaxPixels + static_cast<double>(scenario.camera.width_px) * scenario.camera.height_px) __builtin_trap();
  });
  return 0;
}
