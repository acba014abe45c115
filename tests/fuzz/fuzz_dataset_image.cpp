// Fuzz target dataset_image: the dataset reader with camera/000000.png replaced by the input.
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fovx::fuzz::read_dataset_with("camera/000000.png", data, size, /*verify_images=*/true);
  return 0;
}
