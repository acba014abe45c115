// fovx command line: a thin layer over the library. Exit codes (docs/architecture.md): 0 success, 1 checks
// failed (or an unusable image), 2 bad usage or bad input (with a one-line message on stderr), 3 an
// internal error of fovx's.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <new>

#include "fovx/cli/command_line.hpp"
#include "fovx/cli/exit_status.hpp"
#include "fovx/io/heap_policy.hpp"

namespace {

// CLI11 reports a mistyped command as "A subcommand is required"; this names it and the commands.
std::string unknown_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return "";
  std::string names;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    if (command->get_name() == argv[1]) return "";
    names += (names.empty() ? "" : ", ") + command->get_name();
  }
  return std::string("fovx: unknown command '") + argv[1] + "' (the commands: " + names + ")";
}

// Runs the command that was parsed; its exit status.
int run_parsed(const std::vector<fovx::cli::CommandLine>& commands) {
  try {
    for (const fovx::cli::CommandLine& command : commands) {
      if (*command.command) return command.run(std::cout, std::cerr);
    }
  } catch (const std::bad_alloc&) {
    std::cerr << "fovx: not enough memory for this run: an input (or an option such as --resolution) asks for more than this "
                 "machine has\n";
    return 2;
  } catch (const std::exception& e) {
    return fovx::cli::reported_exit_status(e, std::cerr);
  }
  return 2;
}

// Parses the command line and runs the command it names; its exit status.
int run_command(int argc, char** argv) {
  CLI::App app{"fovx: reference implementation of Krause (2016), camera-extended field of view of a laser scanner"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("fovx ") + FOVX_VERSION);
  const std::vector<fovx::cli::CommandLine> commands = fovx::cli::fovx_command_lines(app);
  if (const std::string unknown = unknown_command(app, argc, argv); !unknown.empty()) {
    std::cerr << unknown << "\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints help (status 0) or the usage error; every usage error exits 2, as input errors do.
    return app.exit(e) == 0 ? 0 : 2;
  }
  return run_parsed(commands);
}

}  // namespace

// An answer on standard output counts only if it was written: on a full disk or a closed pipe the run
// fails even where the command itself succeeded (conform, eval, trace, dataset check print their results
// there and nothing else).
int main(int argc, char** argv) {
  fovx::keep_freed_memory_for_reuse();
  const int status = run_command(argc, argv);
  std::cout.flush();
  if (std::cout.good() && std::fflush(stdout) == 0 && std::ferror(stdout) == 0) return status;
  std::cerr << "fovx: writing to standard output failed (a full disk, or a closed pipe?)\n";
  return status == 0 ? 2 : status;
}
