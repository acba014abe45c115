// Fuzz target bag: a ROS1 bag as `fovx import-bag` reads it: rosbag_storage's reader, the conversion of
// its messages, the dataset written and then checked as `fovx dataset check` does. The messages read and
// those held are bounded at 256 MiB here (64 and 4 GiB in the tool): a bag that asks for more must be
// refused, not reach the fuzzer's memory limit.
#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/rosbag/bag_import.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path directory = fovx::fuzz::scratch_directory();
  fovx::fuzz::write_input(directory / "input.bag", data, size);
  fovx::rosbag_io::ImportOptions options;
  options.max_held_bytes = std::uint64_t{256} << 20;
  options.max_read_bytes = std::uint64_t{256} << 20;
  fovx::fuzz::expecting_only_fovx_errors([&] {
    fovx::rosbag_io::import_bag(directory / "input.bag", directory / "imported", options);
    fovx::dataset::DatasetReport report;
    (void)fovx::dataset::read_dataset(directory / "imported", report, fovx::dataset::ReadOptions{true, {}});
  });
  return 0;
}
