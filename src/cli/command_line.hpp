#pragma once
// The command line of fovx: each command adds its subcommand and options to the app and returns what
// runs it once the line is parsed. main.cpp only parses and dispatches.

#include <CLI/CLI.hpp>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "fovx/cli/dataset_input.hpp"
#include "fovx/cli/map_command.hpp"

namespace fovx::cli {

/// A command on the command line: its CLI11 subcommand, and what runs it after parsing. The variables
/// its options write into are owned by run, so they live as long as the command can run.
struct CommandLine {
  CLI::App* command = nullptr;
  std::function<int(std::ostream& out, std::ostream& err)> run;
};

/// Every command of fovx, added to app in the order of its help.
std::vector<CommandLine> fovx_command_lines(CLI::App& app);

// The families of commands (protocol_command_lines.cpp, data_command_lines.cpp, pipeline_command_lines.cpp).
CommandLine eval_command_line(CLI::App& app);
CommandLine conform_command_line(CLI::App& app);
CommandLine trace_command_line(CLI::App& app);
CommandLine simulate_command_line(CLI::App& app);
CommandLine dataset_check_command_line(CLI::App& app);
CommandLine import_bag_command_line(CLI::App& app);
CommandLine export_bag_command_line(CLI::App& app);
CommandLine demo_command_line(CLI::App& app);
CommandLine edges_command_line(CLI::App& app);
CommandLine map_command_line(CLI::App& app);
CommandLine calibrate_command_line(CLI::App& app);
CommandLine fuse_command_line(CLI::App& app);
CommandLine validate_command_line(CLI::App& app);

// Options that several commands share.

/// The help of --z-max-f, on fovx fuse and with the fusion options.
inline constexpr char kZMaxFHelp[] = "Z_max,F in metres, the camera's reach (inf: none, Table 4.2; 30: the laser's, as before)";

/// The options of the fused map, shared by fovx map --fusion and fovx validate; prefix opens each help.
void add_fusion_options(CLI::App& command, FusionRequest& fusion, const std::string& prefix);

/// --skip-bad-rows: a dataset whose check fails is refused unless the user takes the rows that could be read.
void add_skip_bad_rows(CLI::App& command, DamagedRows& rows);

/// -q, --quiet: long commands report progress on stderr (cli/progress_report.hpp) unless asked not to.
void add_quiet(CLI::App& command, bool& quiet);

}  // namespace fovx::cli
