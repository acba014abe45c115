// Fuzz target dataset_navigation: the dataset reader with navigation.csv replaced by the input.
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fovx::fuzz::read_dataset_with("navigation.csv", data, size, /*verify_images=*/false);
  return 0;
}
