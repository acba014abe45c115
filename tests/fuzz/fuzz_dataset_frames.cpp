// Fuzz target dataset_frames: the dataset reader with camera/frames.csv replaced by the input.
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fovx::fuzz::read_dataset_with("camera/frames.csv", data, size, /*verify_images=*/true);
  return 0;
}
