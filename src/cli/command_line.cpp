#include "fovx/cli/command_line.hpp"

namespace fovx::cli {

std::vector<CommandLine> fovx_command_lines(CLI::App& app) {
  return {demo_command_line(app),      eval_command_line(app),     conform_command_line(app),       trace_command_line(app),
          edges_command_line(app),     simulate_command_line(app), dataset_check_command_line(app), map_command_line(app),
          calibrate_command_line(app), fuse_command_line(app),     validate_command_line(app),      import_bag_command_line(app),
          export_bag_command_line(app)};
}

void add_fusion_options(CLI::App& command, FusionRequest& fusion, const std::string& prefix) {
  command.add_option("--fusion-step", fusion.step_rad, prefix + "the sampling step Δ_s in rad (0: d_m over the laser's Z_max)")
      ->capture_default_str();
  command.add_option("--z-min", fusion.z_min_m, prefix + "Z_min of eq. 4.14 in metres")->capture_default_str();
  command.add_option("--z-max-f", fusion.z_max_f_m, prefix + kZMaxFHelp)->capture_default_str();
  command.add_option("--combination", fusion.combination, prefix + "how η_d and η(Z) combine, product or minimum")->capture_default_str();
  command
      .add_option("--point-rule", fusion.point_rule,
                  prefix + "the approximated points' rule, C (the map's tolerances), keep (C, never lowering an occupied cell) or plain")
      ->capture_default_str();
  command.add_option("--fusion-scans", fusion.buffered_scans, prefix + "scans in the laser buffer (n_buf)")->capture_default_str();
  command
      .add_option("--snapshot-weight", fusion.snapshot_weight,
                  prefix +
                      "point (as printed: every approximated point one update) or cell (beyond the print: one update per cell and "
                      "snapshot, ALG-snapshot-cell-update)")
      ->capture_default_str();
}

void add_skip_bad_rows(CLI::App& command, DamagedRows& rows) {
  command.add_flag_function(
      "--skip-bad-rows", [&rows](std::int64_t) { rows = DamagedRows::skip; },
      "Use a dataset whose check reports problems: skip the bad rows (each named with file and line) and count them");
}

void add_quiet(CLI::App& command, bool& quiet) {
  command.add_flag("-q,--quiet", quiet, "No progress on stderr (results and problems are still reported)");
}

}  // namespace fovx::cli
