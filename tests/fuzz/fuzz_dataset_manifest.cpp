// Fuzz target dataset_manifest: the dataset reader with manifest.json replaced by the input.
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fovx::fuzz::read_dataset_with("manifest.json", data, size, /*verify_images=*/false);
  return 0;
}
