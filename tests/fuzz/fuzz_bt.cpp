// Fuzz target bt: a .bt file as `fovx map --view` reads it: checked, then read by OctoMap, then drawn.
#include <octomap/OcTree.h>

#include "fuzz_support.hpp"
#include "map/bt_file_check.hpp"
#include "map/map_view.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file = fovx::fuzz::scratch_directory() / "map.bt";
  fovx::fuzz::write_input(file, data, size);
  fovx::fuzz::expecting_only_fovx_errors([&] {
    const fovx::BtFileSummary checked = fovx::checked_bt_file(file);
    octomap::OcTree map(checked.resolution_m);
    if (map.readBinary(file.string())) (void)fovx::occupancy_views(map);
  });
  return 0;
}
