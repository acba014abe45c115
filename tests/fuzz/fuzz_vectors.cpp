// Fuzz target vectors: a conformance vector file as `fovx conform` runs it.
#include <sstream>

#include "fovx/conformance/vector_runner.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file = fovx::fuzz::scratch_directory() / "vectors.jsonl";
  fovx::fuzz::write_input(file, data, size);
  std::ostringstream report;
  fovx::fuzz::expecting_only_fovx_errors([&] { (void)fovx::conformance::run_vector_files({file}, report); });
  return 0;
}
