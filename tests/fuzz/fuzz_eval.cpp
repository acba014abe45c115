// Fuzz target eval: `fovx eval ID` with the first line of the input as ID and the rest as its stdin.
#include <nlohmann/json.hpp>
#include <string>

#include "fovx/conformance/registry.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const auto line_end = input.find('\n');
  if (line_end == std::string::npos) return 0;
  const nlohmann::json inputs = nlohmann::json::parse(input.substr(line_end + 1), nullptr, /*allow_exceptions=*/false);
  if (inputs.is_discarded()) return 0;
  fovx::fuzz::expecting_only_fovx_errors([&] { (void)fovx::conformance::evaluate(input.substr(0, line_end), inputs); });
  return 0;
}
