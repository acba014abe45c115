#include "fovx/cli/demo_command.hpp"

#include <ostream>

#include "fovx/cli/demo_report.hpp"
#include "fovx/cli/fuse_command.hpp"
#include "fovx/cli/map_command.hpp"
#include "fovx/cli/simulate_command.hpp"
#include "fovx/cli/validate_command.hpp"
#include "fovx/core/result_directory.hpp"

namespace fovx::cli {
namespace {

// A scenario simulated (docs/simulator.md), with the pictures of one camera frame.
int simulate_scenario(const DemoRequest& request, const std::string& scenario, const std::string& dataset, int picture_frame,
                      std::ostream& out, std::ostream& err) {
  SimulateRequest simulate;
  simulate.scenario = scenario;
  simulate.output_dir = dataset;
  simulate.options.max_scans = request.scans;
  simulate.options.picture_frame = request.scans ? 0 : picture_frame;
  simulate.quiet = request.quiet;
  return run_simulate(simulate, out, err);
}

// The validation with the defaults of fovx validate.
ValidateRequest validate_request(const std::string& dataset, const std::filesystem::path& out_dir, bool quiet) {
  ValidateRequest v;
  v.quiet = quiet;
  v.dataset_dir = dataset;
  v.out_dir = out_dir;
  return v;
}

MapRequest map_request(const DemoRequest& request, const std::string& dataset, const std::string& name, const char* preset) {
  MapRequest map;
  map.dataset_dir = dataset;
  map.quiet = request.quiet;
  map.output_bt = (request.out_dir / (name + ".bt")).string();
  map.approach = approach_preset(preset);
  return map;
}

int map_laser_only(const DemoRequest& request, const std::string& dataset, std::ostream& out, std::ostream& err) {
  for (const char* preset : {"C4", "plain"}) {
    out << "\n";
    if (const int status = run_map(map_request(request, dataset, "meadow_" + std::string(preset), preset), out, err); status != 0) {
      return status;
    }
  }
  return 0;
}

// OT_F of §4.5 with C(4), and with A(3), whose fine cells keep the goal posts that C(4) frees
// (docs/validation.md); the approximated points' rule C needs approach C, so A(3) takes plain.
int map_fused(const DemoRequest& request, const std::string& dataset, std::ostream& out, std::ostream& err) {
  for (const char* preset : {"C4", "A3"}) {
    out << "\n";
    MapRequest map = map_request(request, dataset, "meadow_fused_" + std::string(preset), preset);
    map.fusion = FusionRequest{};
    if (map.approach.approach != FreeMarkingApproach::C) map.fusion->point_rule = "plain";
    if (const int status = run_map(map, out, err); status != 0) return status;
  }
  return 0;
}

}  // namespace

int run_demo(const DemoRequest& request, std::ostream& out, std::ostream& err) {
  out << "fovx demo: the meadow overflight of §3.2.5/§4.6.2, simulated (docs/simulator.md), mapped laser-only with the\n"
      << "remedy C(4) of §3.2.4 and with plain insertion (docs/mapping.md), fused with the camera (§4.5) with C(4)\n"
      << "and with A(3), one snapshot of the cooperative fusion (docs/fusion.md), and the validation of §4.6.2 with the fused map "
         "(docs/validation.md); then the same\n"
      << "validation on a second scenario, a facade with an overhang, a tree trunk and a wire fence\n\n";
  ResultInPlace result(request.out_dir, "fovx demo");
  // The report speaks for the whole directory: the last run's goes before anything it describes changes.
  if (result.made_before(kReportFile)) std::filesystem::remove(request.out_dir / kReportFile);
  DemoOutputs o{request.out_dir,
                request.out_dir / "meadow",
                request.out_dir / "fuse",
                request.out_dir / "validation",
                request.scans ? *request.scans * 3 / 8 : 240,
                request.out_dir / "facade",
                request.out_dir / "facade_validation"};
  const std::string dataset = o.dataset.string();
  if (const int status = simulate_scenario(request, "meadow", dataset, 240, out, err); status != 0) return status;
  if (const int status = map_laser_only(request, dataset, out, err); status != 0) return status;
  if (const int status = map_fused(request, dataset, out, err); status != 0) return status;
  out << "\n";
  FuseRequest fuse;
  fuse.dataset_dir = dataset;
  fuse.output_dir = o.fuse_dir.string();
  fuse.frame = o.fused_frame;
  fuse.quiet = request.quiet;
  if (const int status = run_fuse(fuse, out, err); status != 0) return status;
  out << "\n";
  const int validated = run_validate(validate_request(dataset, o.validation, request.quiet), out, err);
  if (validated > 1) return validated;
  out << "\nThe second scenario, with structure above and below the scan plane:\n";
  if (const int status = simulate_scenario(request, "facade", o.second_dataset.string(), 120, out, err); status != 0) return status;
  out << "\n";
  const int second = run_validate(validate_request(o.second_dataset.string(), o.second_validation, request.quiet), out, err);
  if (second > 1) return second;
  const auto report = write_demo_report(o);
  result.complete();
  out << "\nThe report: " << report.string() << " (self-contained; open it in a browser).\n"
      << "Open the maps (.bt) with octovis; the .json files hold the summaries, " << (o.dataset / "pictures").string()
      << " a camera frame with its scan and a top view.\n";
  return validated != 0 ? validated : second;
}

}  // namespace fovx::cli
