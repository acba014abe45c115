// Fuzz target scenario: a scenario file as `fovx simulate` reads it, with the sampling times and the
// target views it implies (what decides how long a simulation runs).
#include "core/random.hpp"
#include "fuzz_support.hpp"
#include "sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file = fovx::fuzz::scratch_directory() / "scenario.json";
  fovx::fuzz::write_input(file, data, size);
  fovx::fuzz::expecting_only_fovx_errors([&] {
    fovx::sim::Scenario scenario = fovx::sim::load_scenario(file);
    fovx::Rng rng(scenario.seed);
    fovx::sim::resolve_target_views(scenario, rng);
    (void)fovx::sim::scan_start_times(scenario);
    (void)fovx::sim::exposure_times(scenario);
  });
  return 0;
}
