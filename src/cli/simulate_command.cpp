#include "fovx/cli/simulate_command.hpp"

#include <chrono>
#include <iomanip>
#include <ostream>

#include "fovx/cli/data_directory.hpp"
#include "fovx/cli/progress_report.hpp"
#include "fovx/dataset/dataset_reader.hpp"

namespace fovx::cli {
namespace {

namespace fs = std::filesystem;

void print_report(const dataset::Dataset& data, const dataset::DatasetReport& report, std::ostream& out) {
  const auto& n = report.readings;
  out << "  scans " << data.scans.size() << " × " << data.manifest.laser.beam_count << " beams: " << n.valid << " valid, " << n.no_echo_inf
      << " no echo (+inf), " << n.too_close_neg_inf << " too close (-inf), " << n.invalid_nan << " invalid (nan)\n";
  out << "  camera frames " << data.frames.size() << " (" << report.images_checked << " images checked), "
      << "navigation solutions " << data.navigation.size();
  if (!data.navigation.empty()) {
    const auto& first = data.navigation.front();
    out << ", latency " << std::fixed << std::setprecision(3) << first.t_publish_s - first.solution.t_nav_s << " s";
    out.unsetf(std::ios::floatfield);
  }
  out << "\n";
  if (data.truth) out << "  truth: " << data.truth->beams.size() << " beam poses, " << data.truth->exposures.size() << " exposure poses\n";
  if (report.skipped_rows > 0) out << "  " << report.skipped_rows << " rows skipped because of the problems above\n";
}

}  // namespace

int run_dataset_check(const std::string& directory, std::ostream& out, std::ostream& err) {
  dataset::DatasetReport report;
  const dataset::Dataset data = dataset::read_dataset(directory, report, dataset::ReadOptions{true, {}});
  for (const std::string& problem : report.problems) err << problem << "\n";
  out << directory << ": " << (report.ok() ? "ok" : std::to_string(report.problems.size()) + " problem(s)") << "\n";
  print_report(data, report, out);
  return report.ok() ? 0 : 1;
}

int run_simulate(const SimulateRequest& request, std::ostream& out, std::ostream& err) {
  const fs::path file = sim::scenario_path(request.scenario, request.scenario_dir.empty() ? scenario_directory() : request.scenario_dir);
  const auto started = std::chrono::steady_clock::now();
  const sim::Scenario scenario = sim::prepared_scenario(sim::load_scenario(file), request.options);
  ProgressReport progress(err, "fovx simulate", request.quiet);
  const auto summary = sim::simulate_dataset(scenario, request.options, request.output_dir,
                                             [&progress](const std::string& stage, int done, int total) { progress(stage, done, total); });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  out << "simulated " << scenario.name << " (seed " << summary.seed << ") into " << request.output_dir << ": " << summary.scans
      << " scans, " << summary.frames << " frames, " << summary.navigation_solutions << " navigation solutions in " << std::fixed
      << std::setprecision(1) << seconds << " s\n";
  out.unsetf(std::ios::floatfield);
  for (const auto& picture : summary.pictures) out << "  picture: " << picture.string() << "\n";
  return run_dataset_check(request.output_dir, out, err);
}

}  // namespace fovx::cli
