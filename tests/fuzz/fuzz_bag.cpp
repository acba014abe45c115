// Fuzz target bag: a ROS1 bag as `fovx import-bag` reads it: rosbag_storage's reader, the conversion of
// its messages, the dataset written and then checked as `fovx dataset check` does.
#include "dataset/dataset_reader.hpp"
#include "fuzz_support.hpp"
#include "rosbag/bag_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path directory = fovx::fuzz::scratch_directory();
  fovx::fuzz::write_input(directory / "input.bag", data, size);
  fovx::fuzz::expecting_only_fovx_errors([&] {
    fovx::rosbag_io::import_bag(directory / "input.bag", directory / "imported", {});
    fovx::dataset::DatasetReport report;
    (void)fovx::dataset::read_dataset(directory / "imported", report, fovx::dataset::ReadOptions{true, {}});
  });
  return 0;
}
