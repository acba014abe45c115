#pragma once
// The benchmarks' command lines, parsed by CLI11 as fovx's own: --help prints the options and exits 0,
// a usage error says what is wrong and exits 2.

#include <CLI/CLI.hpp>
#include <optional>

namespace fovx::bench {

/// nullopt when the options were read; else the exit status after CLI11 printed help or the error.
inline std::optional<int> parse_failure(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
}

}  // namespace fovx::bench
