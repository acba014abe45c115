#include "cli/demo_command.hpp"

#include <ostream>

#include "cli/map_command.hpp"
#include "cli/simulate_command.hpp"

namespace fovx::cli {

int run_demo(const DemoRequest& request, std::ostream& out, std::ostream& err) {
  out << "fovx demo: the meadow overflight of §3.2.5/§4.6.2, simulated (docs/simulator.md) and mapped laser-only\n"
      << "with the remedy C(4) of §3.2.4 and, for comparison, plain insertion (docs/mapping.md)\n\n";
  SimulateRequest simulate;
  simulate.scenario = "meadow";
  simulate.output_dir = (request.out_dir / "meadow").string();
  simulate.options.max_scans = request.scans;
  simulate.options.picture_frame = request.scans ? 0 : 240;
  if (const int status = run_simulate(simulate, out, err); status != 0) return status;
  for (const char* preset : {"C4", "plain"}) {
    out << "\n";
    MapRequest map;
    map.dataset_dir = simulate.output_dir;
    map.output_bt = (request.out_dir / ("meadow_" + std::string(preset) + ".bt")).string();
    map.approach = approach_preset(preset);
    if (const int status = run_map(map, out, err); status != 0) return status;
  }
  out << "\nOpen the maps with octovis; the .json files hold the summaries, the .png files the views, "
      << (request.out_dir / "meadow" / "pictures").string() << " a camera frame with its scan and a top view.\n";
  return 0;
}

}  // namespace fovx::cli
