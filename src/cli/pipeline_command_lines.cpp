// The commands of the dissertation's pipeline: fovx edges (§4.3.1), calibrate (§3.1), map (§3.2, §4.5),
// fuse (§4.3–4.4), validate (§4.6.2), and fovx demo, which runs them on the default scenario.

#include <memory>

#include "fovx/cli/calibrate_command.hpp"
#include "fovx/cli/command_line.hpp"
#include "fovx/cli/demo_command.hpp"
#include "fovx/cli/edges_command.hpp"
#include "fovx/cli/fuse_command.hpp"
#include "fovx/cli/validate_command.hpp"

namespace fovx::cli {
namespace {

struct DemoArguments {
  DemoRequest request;
  std::string out_dir = DemoRequest{}.out_dir.string();
  int scans = 0;
};

struct EdgesArguments {
  EdgesRequest request;
  double low = 0.0;
  double high = 0.0;
};

struct MapArguments {
  MapRequest request;
  ApproachChoice choice;
  std::string view;
  bool no_clamping = false;
  bool fusion = false;
  FusionRequest fusion_request;
  bool enu = false;
};

struct FuseArguments {
  FuseRequest request;
  int frame = 0;
  double time_s = 0.0;
};

struct ValidateArguments {
  ValidateRequest request;
  std::string out_dir;
};

// Runs fovx map as its arguments ask: the views of a map, or a map of a dataset.
int run_map_arguments(const MapArguments& arguments, std::ostream& out, std::ostream& err) {
  MapRequest request = arguments.request;
  request.clamping = !arguments.no_clamping;
  if (arguments.enu) request.frame = MapFrame::enu;
  if (arguments.fusion) request.fusion = arguments.fusion_request;
  if (!arguments.view.empty()) return run_map_view(arguments.view, request.output_bt, request.frame, out, err);
  if (request.dataset_dir.empty()) {
    err << "fovx map: give a dataset directory (or --view MAP.bt)\n";
    return 2;
  }
  request.approach = chosen_approach(arguments.choice);
  return run_map(request, out, err);
}

// The arguments of fovx map that choose the approach of §3.2 (Table 3.1).
void add_approach_options(CLI::App& map, ApproachChoice& choice) {
  map.add_option("--preset", choice.preset, "plain, A2, A3, B1…B4, andert, C1…C4 (Table 3.1); default C4");
  map.add_option("--integration", choice.integration, "plain, A, B, andert or C, with the parameters below");
  map.add_option("--levels", choice.levels, "A: insert this many levels finer (d_in − d_out)")->capture_default_str();
  map.add_option("--buffered-scans", choice.buffered_scans, "B: scans in the FIFO (j)")->capture_default_str();
  map.add_option("--th-free", choice.th_free, "C: free cells tolerated between occupied ones")->capture_default_str();
  map.add_option("--th-occ", choice.th_occ, "C: occupied cells tolerated in a row")->capture_default_str();
}

}  // namespace

CommandLine demo_command_line(CLI::App& app) {
  auto arguments = std::make_shared<DemoArguments>();
  auto* demo = app.add_subcommand("demo", "The main job on the default scenario: simulate the meadow, map it with C(4)");
  demo->add_option("--out", arguments->out_dir, "Directory for the dataset, maps and pictures")->capture_default_str();
  auto* scans = demo->add_option("--scans", arguments->scans, "Only the first K scans (a quick run)")->check(CLI::PositiveNumber);
  add_quiet(*demo, arguments->request.quiet);
  return {demo, [arguments, scans](std::ostream& out, std::ostream& err) {
            DemoRequest request = arguments->request;
            request.out_dir = arguments->out_dir;
            if (*scans) request.scans = arguments->scans;
            return run_demo(request, out, err);
          }};
}

CommandLine edges_command_line(CLI::App& app) {
  auto arguments = std::make_shared<EdgesArguments>();
  EdgesRequest& request = arguments->request;
  auto* edges = app.add_subcommand("edges", "Camera preprocessing of §4.3.1: equalise, halve, filter, Canny (automatic thresholds)");
  edges->add_option("image", request.image_path, "Input image (8- or 16-bit, grey or colour)")->required();
  edges->add_option("-o,--output", request.output_path, "Edge image to write (PNG)")->required();
  edges->add_option("--stages", request.stages_dir, "Directory for a PNG of every stage");
  auto* low = edges->add_option("--low", arguments->low, "Manual low threshold (with --high)");
  auto* high = edges->add_option("--high", arguments->high, "Manual high threshold (with --low)");
  edges->add_flag("--grey-histogram", request.grey_level_histogram,
                  "Take the thresholds from the grey-level histogram, as §2.4.2 prints it (default: gradient magnitudes)");
  edges->add_flag("--mean-of-four", request.mean_of_four,
                  "Halve the image by 2×2 means, as §4.3.1 describes it (default: cv::pyrDown, the Gaussian pyramid it names)");
  return {edges, [arguments, low, high](std::ostream& out, std::ostream& err) {
            EdgesRequest given = arguments->request;
            if (*low) given.low = arguments->low;
            if (*high) given.high = arguments->high;
            return run_edges(given, out, err);
          }};
}

CommandLine map_command_line(CLI::App& app) {
  auto arguments = std::make_shared<MapArguments>();
  MapRequest& request = arguments->request;
  auto* map = app.add_subcommand("map", "Laser-only mapping of a dataset into an OctoMap .bt with a remedy of §3.2");
  map->add_option("dataset", request.dataset_dir, "Dataset directory (docs/dataset.md)");
  map->add_option("-o,--output", request.output_bt,
                  "Map to write (.bt, or .ot with every log-odds value; the summary .json and the views .png beside it)")
      ->required();
  add_approach_options(*map, arguments->choice);
  map->add_option("--resolution", request.resolution_m, "Cell size d_m in metres")->capture_default_str()->check(CLI::PositiveNumber);
  map->add_flag("--no-clamping", arguments->no_clamping, "Switch OctoMap's clamping off (pure Bayes sums)");
  map->add_flag("--fusion", arguments->fusion, "The fused map OT_F of §4.5: laser and approximated points (MAP_laser.bt beside it)");
  add_fusion_options(*map, arguments->fusion_request, "--fusion: ");
  map->add_flag("--enu", arguments->enu,
                "Write the map files in ENU (x east, y north, z up) for z-up tools such as octovis; default o (NED). With --view: the file "
                "is in ENU");
  map->add_option("--view", arguments->view, "Only render the views of this .bt or .ot into the -o file (.png); coloured by p from a .ot");
  add_skip_bad_rows(*map, request.damaged_rows);
  add_quiet(*map, request.quiet);
  return {map, [arguments](std::ostream& out, std::ostream& err) { return run_map_arguments(*arguments, out, err); }};
}

CommandLine calibrate_command_line(CLI::App& app) {
  auto request = std::make_shared<CalibrateRequest>();
  auto* calibrate = app.add_subcommand("calibrate", "Camera-laser calibration of a calibration dataset (§3.1)");
  calibrate->add_option("dataset", request->dataset_dir, "Dataset directory (docs/dataset.md)")->required();
  calibrate->add_option("-o,--output", request->output_json, "Result (JSON; default DATASET/calibration.json)");
  calibrate->add_option("--overlays", request->overlays_dir, "Directory for one picture per used view");
  calibrate->add_option("--ef", request->ef_rule, "E, F from the laser's line: projection (eq. 3.3 as printed) or beam-on-line (ERR-3.5)")
      ->capture_default_str()
      ->check(CLI::IsMember({"projection", "beam-on-line"}));
  add_skip_bad_rows(*calibrate, request->damaged_rows);
  return {calibrate, [request](std::ostream& out, std::ostream& err) { return run_calibrate(*request, out, err); }};
}

CommandLine fuse_command_line(CLI::App& app) {
  auto arguments = std::make_shared<FuseArguments>();
  FuseRequest& request = arguments->request;
  auto* fuse = app.add_subcommand("fuse", "Cooperative fusion of §4.3-4.4: a snapshot per camera frame, pictures, truth comparison");
  fuse->add_option("dataset", request.dataset_dir, "Dataset directory (docs/dataset.md)")->required();
  fuse->add_option("-o,--output", request.output_dir, "Directory for the records and pictures")->required();
  auto* frame = fuse->add_option("--frame", arguments->frame, "Pictures and the full record of this frame")->check(CLI::NonNegativeNumber);
  auto* time = fuse->add_option("--time", arguments->time_s, "… of the frame nearest this exposure time (s)");
  fuse->add_flag("--all", request.all, "A record and the truth comparison for every frame, and the totals");
  fuse->add_option("--scans", request.scans, "Scans in the laser buffer (n_buf: the latest and n_buf - 1 older)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  fuse->add_option("--z-max-f", request.z_max_f_m, kZMaxFHelp)->capture_default_str();
  add_skip_bad_rows(*fuse, request.damaged_rows);
  add_quiet(*fuse, request.quiet);
  return {fuse, [arguments, frame, time](std::ostream& out, std::ostream& err) {
            FuseRequest given = arguments->request;
            if (*frame) given.frame = arguments->frame;
            if (*time) given.time_s = arguments->time_s;
            return run_fuse(given, out, err);
          }};
}

CommandLine validate_command_line(CLI::App& app) {
  auto arguments = std::make_shared<ValidateArguments>();
  ValidateRequest& request = arguments->request;
  auto* validate =
      app.add_subcommand("validate", "Validation of §4.6.2 on a simulated dataset: Table 4.3 after every scan, Figs. 4.36-4.38");
  validate->add_option("dataset", request.dataset_dir, "Simulated dataset directory (with truth/)")->required();
  validate->add_option("-o,--output", arguments->out_dir, "Directory for curves.csv, summary.json, the figures and the trees")->required();
  validate->add_option("--camera-step", request.camera_step_px, "OT_G: sample every this many pixels of the true range images")
      ->capture_default_str();
  validate->add_option("--tree-height", request.tree_height, "h of n = 8^h in eq. 4.16 (ERR-4.14), 1 to 16")->capture_default_str();
  add_fusion_options(*validate, request.fusion, "OT_F: ");
  add_skip_bad_rows(*validate, request.damaged_rows);
  add_quiet(*validate, request.quiet);
  return {validate, [arguments](std::ostream& out, std::ostream& err) {
            ValidateRequest given = arguments->request;
            given.out_dir = arguments->out_dir;
            return run_validate(given, out, err);
          }};
}

}  // namespace fovx::cli
