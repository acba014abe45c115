// Fuzz target dataset_scans: the dataset reader with laser/scans.csv replaced by the input.
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fovx::fuzz::read_dataset_with("laser/scans.csv", data, size, /*verify_images=*/false);
  return 0;
}
