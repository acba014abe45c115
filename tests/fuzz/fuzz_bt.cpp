// Fuzz target bt: a map file (.bt or .ot, told apart by its first line) as `fovx map --view` reads it: checked,
// then read by OctoMap, then drawn.
#include "fovx/io/map_file_reader.hpp"
#include "fovx/map/map_view.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file = fovx::fuzz::scratch_directory() / "map.bt";
  fovx::fuzz::write_input(file, data, size);
  fovx::fuzz::expecting_only_fovx_errors([&] {
    const fovx::MapFile map = fovx::read_map_file(file);
    (void)fovx::occupancy_views(*map.tree,
                                map.has_probabilities() ? fovx::ViewColouring::by_probability : fovx::ViewColouring::occupied_only);
  });
  return 0;
}
