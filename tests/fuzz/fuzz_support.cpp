#include "fuzz_support.hpp"

#include <unistd.h>
#include <fstream>

#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/map/free_marking_approaches.hpp"
#include "fovx/pipeline/dataset_rays.hpp"

namespace fovx::fuzz {

namespace fs = std::filesystem;

fs::path scratch_directory() {
  const fs::path base = fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
  const fs::path dir = base / ("fovx-fuzz-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write_input(const fs::path& file, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

namespace {

fs::path dataset_copy() {
  static const fs::path copy = [] {
    const fs::path dir = scratch_directory() / "dataset";
    fs::copy(fs::path(FOVX_SOURCE_DIR) / "fixtures/fuzz/dataset-template", dir, fs::copy_options::recursive);
    return dir;
  }();
  return copy;
}

}  // namespace

void read_dataset_with(const std::string& relative_file, const std::uint8_t* data, std::size_t size, bool verify_images) {
  const fs::path dir = dataset_copy();
  write_input(dir / relative_file, data, size);
  expecting_only_fovx_errors([&] {
    dataset::DatasetReport report;
    const dataset::Dataset read = dataset::read_dataset(dir, report, dataset::ReadOptions{verify_images, {}});
    RayCounts counts;
    FreeMarkingMapper mapper(0.5, approach_preset("C4"), inverse_model_presets::laser_hit_p08());
    for (const ScanRays& scan : dataset_scan_rays(read, counts)) mapper.add_scan(scan);
  });
}

}  // namespace fovx::fuzz
