// fovx command line: a thin layer over the library. Exit codes: 0 success, 1 checks failed (or an
// unusable image), 2 bad usage or bad input (with a one-line message on stderr).

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <new>
#include <nlohmann/json.hpp>

#include "cli/bag_commands.hpp"
#include "cli/calibrate_command.hpp"
#include "cli/data_directory.hpp"
#include "cli/demo_command.hpp"
#include "cli/edges_command.hpp"
#include "cli/exit_status.hpp"
#include "cli/fuse_command.hpp"
#include "cli/map_command.hpp"
#include "cli/simulate_command.hpp"
#include "cli/trace_command.hpp"
#include "cli/validate_command.hpp"
#include "conformance/registry.hpp"
#include "conformance/vector_runner.hpp"
#include "core/invalid_argument.hpp"
#include "io/heap_policy.hpp"
#include "rosbag/bag_time.hpp"

namespace {

namespace fs = std::filesystem;

// One evaluation; returns the message of a failure, or an empty string.
std::string evaluate_to(const std::string& id, const std::string& text, std::ostream& out) {
  using namespace fovx::conformance;
  const nlohmann::json inputs = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (inputs.is_discarded()) return "not one valid JSON object";
  try {
    out << evaluate(id, inputs).dump() << "\n";
    return "";
  } catch (const ProtocolError& e) {
    return e.what();
  } catch (const fovx::InvalidArgument& e) {
    return std::string("rejected: ") + e.what();
  }
}

// What fovx eval was asked: one ID, or the list; with jsonl one object a line, and with keep_going a
// failing line does not end the batch (the sweeps of tools/sweeps/ evaluate thousands of cases in one run).
struct EvalRequest {
  std::string id;
  bool list = false;
  bool jsonl = false;
  bool keep_going = false;
};

int run_eval(const EvalRequest& request) {
  const std::string& id = request.id;
  if (request.list) {
    for (const auto& e : fovx::conformance::all_evaluators()) std::cout << e.id << "\n";
    return 0;
  }
  try {
    fovx::conformance::evaluator_of(id);  // an unknown ID is said before stdin is waited for
  } catch (const fovx::conformance::ProtocolError& e) {
    std::cerr << "fovx eval " << id << ": " << e.what() << "\n";
    return 2;
  }
  if (!request.jsonl) {
    const std::string text{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
    const std::string failure = evaluate_to(id, text, std::cout);
    if (failure.empty()) return 0;
    std::cerr << "fovx eval " << id << ": stdin: " << failure << "\n";
    return 2;
  }
  std::string line;
  bool failed = false;
  for (int number = 1; std::getline(std::cin, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string failure = evaluate_to(id, line, std::cout);
    if (!failure.empty()) {
      std::cerr << "fovx eval " << id << ": stdin line " << number << ": " << failure << "\n";
      if (!request.keep_going) return 2;
      failed = true;
    }
  }
  return failed ? 2 : 0;
}

int run_conform(const std::vector<std::string>& files, const std::string& only_id) {
  std::vector<fs::path> paths(files.begin(), files.end());
  const auto counts = fovx::conformance::run_vector_files(paths, std::cout, only_id);
  return counts.failed == 0 ? 0 : 1;
}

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

const std::string z_max_f_help = "Z_max,F in metres, the camera's reach (inf: none, Table 4.2; 30: the laser's, as before)";

// The options of the fused map, shared by fovx map --fusion and fovx validate.
void add_fusion_options(CLI::App& command, fovx::cli::FusionRequest& fusion, const std::string& prefix) {
  command.add_option("--fusion-step", fusion.step_rad, prefix + "the sampling step Δ_s in rad (0: d_m over the laser's Z_max)")
      ->capture_default_str();
  command.add_option("--z-min", fusion.z_min_m, prefix + "Z_min of eq. 4.14 in metres")->capture_default_str();
  command.add_option("--z-max-f", fusion.z_max_f_m, prefix + z_max_f_help)->capture_default_str();
  command.add_option("--combination", fusion.combination, prefix + "how η_d and η(Z) combine, product or minimum")->capture_default_str();
  command
      .add_option("--point-rule", fusion.point_rule,
                  prefix + "the approximated points' rule, C (the map's tolerances), keep (C, never lowering an occupied cell) or plain")
      ->capture_default_str();
  command.add_option("--fusion-scans", fusion.buffered_scans, prefix + "scans in the laser buffer (n_buf)")->capture_default_str();
}

// A dataset whose check fails is refused unless the user takes the rows that could be read.
void add_skip_bad_rows(CLI::App& command, fovx::cli::DamagedRows& rows) {
  command.add_flag_function(
      "--skip-bad-rows", [&rows](std::int64_t) { rows = fovx::cli::DamagedRows::skip; },
      "Use a dataset whose check reports problems: skip the bad rows (each named with file and line) and count them");
}

// The topics of fovx import-bag and export-bag (rosbag/bag_topics.hpp), each with its default.
void add_bag_topic_options(CLI::App& command, fovx::rosbag_io::BagTopics& topics) {
  command.add_option("--scan-topic", topics.scan, "sensor_msgs/LaserScan")->capture_default_str();
  command.add_option("--image-topic", topics.image, "sensor_msgs/Image (mono8; rgb8, bgr8, rgba8, bgra8 converted to grey)")
      ->capture_default_str();
  command.add_option("--camera-info-topic", topics.camera_info, "sensor_msgs/CameraInfo (plumb_bob)")->capture_default_str();
  command.add_option("--fix-topic", topics.fix, "sensor_msgs/NavSatFix")->capture_default_str();
  command.add_option("--imu-topic", topics.imu, "sensor_msgs/Imu (orientation, body rates, specific force)")->capture_default_str();
  command.add_option("--velocity-topic", topics.velocity, "geometry_msgs/TwistStamped, ENU velocity")->capture_default_str();
  command.add_option("--dataset-topic", topics.dataset, "std_msgs/String: the manifest fovx export-bag records")->capture_default_str();
}

// Long commands report progress on stderr (cli/progress_report.hpp) unless asked not to.
void add_quiet(CLI::App& command, bool& quiet) {
  command.add_flag("-q,--quiet", quiet, "No progress on stderr (results and problems are still reported)");
}

// Parses the command line and runs the command it names; its exit status.
int run_command(int argc, char** argv) {
  CLI::App app{"fovx: reference implementation of Krause (2016), camera-extended field of view of a laser scanner"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("fovx ") + FOVX_VERSION);

  fovx::cli::DemoRequest demo_request;
  std::string demo_out = demo_request.out_dir.string();
  int demo_scans = 0;
  auto* demo = app.add_subcommand("demo", "The main job on the default scenario: simulate the meadow, map it with C(4)");
  demo->add_option("--out", demo_out, "Directory for the dataset, maps and pictures")->capture_default_str();
  auto* demo_short = demo->add_option("--scans", demo_scans, "Only the first K scans (a quick run)")->check(CLI::PositiveNumber);
  add_quiet(*demo, demo_request.quiet);

  EvalRequest eval_request;
  auto* eval = app.add_subcommand("eval", "Evaluate one spec entry: JSON inputs on stdin, JSON outputs on stdout");
  eval->add_option("id", eval_request.id, "Spec ID, e.g. EQ-2.4");
  eval->add_flag("--list", eval_request.list, "List the spec IDs that can be evaluated");
  auto* eval_jsonl = eval->add_flag("--jsonl", eval_request.jsonl, "Batch: one JSON object of inputs per stdin line, one output line each");
  eval->add_flag("--keep-going", eval_request.keep_going,
                 "With --jsonl: a failing line is reported and the batch goes on (exit status 2 at the end)")
      ->needs(eval_jsonl);

  std::vector<std::string> vector_files;
  auto* conform = app.add_subcommand("conform", "Run conformance vector files (.jsonl) or directories of them");
  conform->add_option("files", vector_files, "Vector files or directories")->required();
  std::string conform_id;
  conform->add_option("--id", conform_id, "Run only the vectors of this spec ID");

  fovx::cli::TraceRequest trace_request;
  std::string trace_root = fovx::cli::default_trace_root().string(), trace_html, trace_seed;
  auto* trace = app.add_subcommand("trace", "Print the spec coverage table; fails when traceability is broken");
  trace->add_option("--root", trace_root, "Project root holding spec/, src/, tests/, fixtures/ (default: the checkout of a build tree)")
      ->capture_default_str();
  trace->add_option("query", trace_request.query,
                    "An EQ- or ALG- ID, or an equation number as printed ((2.20), \\tag{4.13}, eq. 4.13): its dissertation "
                    "lines, spec entry, errata, functions, tests and vectors on one screen");
  trace->add_option("--html", trace_html, "Write the whole trace as a static site into this directory (index.html)");
  trace->add_option("--seed", trace_seed, "The dissertation's text (default: ROOT/../shared/seed/000_512325ba376726f9.txt when it exists)");

  fovx::cli::EdgesRequest edges_request;
  double edges_low = 0.0, edges_high = 0.0;
  auto* edges = app.add_subcommand("edges", "Camera preprocessing of §4.3.1: equalise, halve, filter, Canny (automatic thresholds)");
  edges->add_option("image", edges_request.image_path, "Input image (8- or 16-bit, grey or colour)")->required();
  edges->add_option("-o,--output", edges_request.output_path, "Edge image to write (PNG)")->required();
  edges->add_option("--stages", edges_request.stages_dir, "Directory for a PNG of every stage");
  auto* low = edges->add_option("--low", edges_low, "Manual low threshold (with --high)");
  auto* high = edges->add_option("--high", edges_high, "Manual high threshold (with --low)");
  edges->add_flag("--grey-histogram", edges_request.grey_level_histogram,
                  "Take the thresholds from the grey-level histogram, as §2.4.2 prints it (default: gradient magnitudes)");
  edges->add_flag("--mean-of-four", edges_request.mean_of_four,
                  "Halve the image by 2×2 means, as §4.3.1 describes it (default: cv::pyrDown, the Gaussian pyramid it names)");

  fovx::cli::SimulateRequest simulate_request;
  std::uint64_t simulate_seed = 0;
  int simulate_scans = 0, simulate_picture = 0;
  auto* simulate = app.add_subcommand("simulate", "Simulate a scenario into a dataset (docs/simulator.md, docs/dataset.md)");
  simulate
      ->add_option("scenario", simulate_request.scenario,
                   "Scenario name (meadow, calib-target, extent, …: a file NAME.json in --scenario-dir) or a scenario file")
      ->required();
  simulate->add_option("--scenario-dir", simulate_request.scenario_dir, "Where scenario names are looked up")
      ->default_str(fovx::cli::scenario_directory().string());
  simulate->add_option("-o,--output", simulate_request.output_dir, "Dataset directory to write")->required();
  auto* seed = simulate->add_option("--seed", simulate_seed, "Random seed (default: the scenario's)");
  auto* scans =
      simulate->add_option("--scans", simulate_scans, "Keep only the first K scans (or target views)")->check(CLI::PositiveNumber);
  auto* picture =
      simulate->add_option("--picture-frame", simulate_picture, "Also write pictures/: this frame with its scan, and a top view")
          ->check(CLI::NonNegativeNumber);
  simulate->add_option("--threads", simulate_request.options.threads, "Worker threads (default: all cores)");
  add_quiet(*simulate, simulate_request.quiet);

  std::string dataset_dir;
  auto* dataset = app.add_subcommand("dataset", "Work with datasets (docs/dataset.md)");
  dataset->require_subcommand(1);
  auto* dataset_check = dataset->add_subcommand("check", "Check a dataset; report every problem with file and line");
  dataset_check->add_option("directory", dataset_dir, "Dataset directory")->required();

  fovx::cli::MapRequest map_request;
  fovx::cli::ApproachChoice map_choice;
  std::string map_view;
  auto* map = app.add_subcommand("map", "Laser-only mapping of a dataset into an OctoMap .bt with a remedy of §3.2");
  map->add_option("dataset", map_request.dataset_dir, "Dataset directory (docs/dataset.md)");
  map->add_option("-o,--output", map_request.output_bt,
                  "Map to write (.bt, or .ot with every log-odds value; the summary .json and the views .png beside it)")
      ->required();
  map->add_option("--preset", map_choice.preset, "plain, A2, A3, B1…B4, andert, C1…C4 (Table 3.1); default C4");
  map->add_option("--integration", map_choice.integration, "plain, A, B, andert or C, with the parameters below");
  map->add_option("--levels", map_choice.levels, "A: insert this many levels finer (d_in − d_out)")->capture_default_str();
  map->add_option("--buffered-scans", map_choice.buffered_scans, "B: scans in the FIFO (j)")->capture_default_str();
  map->add_option("--th-free", map_choice.th_free, "C: free cells tolerated between occupied ones")->capture_default_str();
  map->add_option("--th-occ", map_choice.th_occ, "C: occupied cells tolerated in a row")->capture_default_str();
  map->add_option("--resolution", map_request.resolution_m, "Cell size d_m in metres")->capture_default_str()->check(CLI::PositiveNumber);
  bool map_no_clamping = false;
  map->add_flag("--no-clamping", map_no_clamping, "Switch OctoMap's clamping off (pure Bayes sums)");
  bool map_fusion = false;
  fovx::cli::FusionRequest fusion_request;
  map->add_flag("--fusion", map_fusion, "The fused map OT_F of §4.5: laser and approximated points (MAP_laser.bt beside it)");
  add_fusion_options(*map, fusion_request, "--fusion: ");
  bool map_enu = false;
  map->add_flag("--enu", map_enu,
                "Write the map files in ENU (x east, y north, z up) for z-up tools such as octovis; default o (NED). With --view: the file "
                "is in ENU");
  map->add_option("--view", map_view, "Only render the views of this .bt or .ot into the -o file (.png); coloured by p from a .ot");
  add_skip_bad_rows(*map, map_request.damaged_rows);
  add_quiet(*map, map_request.quiet);

  fovx::cli::CalibrateRequest calibrate_request;
  auto* calibrate = app.add_subcommand("calibrate", "Camera-laser calibration of a calibration dataset (§3.1)");
  calibrate->add_option("dataset", calibrate_request.dataset_dir, "Dataset directory (docs/dataset.md)")->required();
  calibrate->add_option("-o,--output", calibrate_request.output_json, "Result (JSON; default DATASET/calibration.json)");
  calibrate->add_option("--overlays", calibrate_request.overlays_dir, "Directory for one picture per used view");
  calibrate
      ->add_option("--ef", calibrate_request.ef_rule,
                   "E, F from the laser's line: projection (eq. 3.3 as printed) or beam-on-line (ERR-3.5)")
      ->capture_default_str()
      ->check(CLI::IsMember({"projection", "beam-on-line"}));
  add_skip_bad_rows(*calibrate, calibrate_request.damaged_rows);

  fovx::cli::FuseRequest fuse_request;
  int fuse_frame = 0;
  double fuse_time = 0.0;
  auto* fuse = app.add_subcommand("fuse", "Cooperative fusion of §4.3-4.4: a snapshot per camera frame, pictures, truth comparison");
  fuse->add_option("dataset", fuse_request.dataset_dir, "Dataset directory (docs/dataset.md)")->required();
  fuse->add_option("-o,--output", fuse_request.output_dir, "Directory for the records and pictures")->required();
  auto* fuse_at_frame =
      fuse->add_option("--frame", fuse_frame, "Pictures and the full record of this frame")->check(CLI::NonNegativeNumber);
  auto* fuse_at_time = fuse->add_option("--time", fuse_time, "… of the frame nearest this exposure time (s)");
  fuse->add_flag("--all", fuse_request.all, "A record and the truth comparison for every frame, and the totals");
  fuse->add_option("--scans", fuse_request.scans, "Scans in the laser buffer (n_buf: the latest and n_buf - 1 older)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  fuse->add_option("--z-max-f", fuse_request.z_max_f_m, z_max_f_help)->capture_default_str();
  add_skip_bad_rows(*fuse, fuse_request.damaged_rows);
  add_quiet(*fuse, fuse_request.quiet);

  fovx::cli::ValidateRequest validate_request;
  std::string validate_out;
  auto* validate =
      app.add_subcommand("validate", "Validation of §4.6.2 on a simulated dataset: Table 4.3 after every scan, Figs. 4.36-4.38");
  validate->add_option("dataset", validate_request.dataset_dir, "Simulated dataset directory (with truth/)")->required();
  validate->add_option("-o,--output", validate_out, "Directory for curves.csv, summary.json, the figures and the trees")->required();
  validate->add_option("--camera-step", validate_request.camera_step_px, "OT_G: sample every this many pixels of the true range images")
      ->capture_default_str();
  validate->add_option("--tree-height", validate_request.tree_height, "h of n = 8^h in eq. 4.16 (ERR-4.14), 1 to 16")
      ->capture_default_str();
  add_fusion_options(*validate, validate_request.fusion, "OT_F: ");
  add_skip_bad_rows(*validate, validate_request.damaged_rows);
  add_quiet(*validate, validate_request.quiet);

  fovx::cli::ImportBagRequest import_request;
  auto* import_bag = app.add_subcommand(
      "import-bag", "A ROS1 bag as a dataset (docs/rosbag.md): LaserScan, Image, CameraInfo, NavSatFix + Imu + TwistStamped");
  import_bag->add_option("bag", import_request.bag, "The bag (.bag)")->required();
  auto* import_out = import_bag->add_option("-o,--output", import_request.output_dir, "Dataset directory to write");
  import_bag->add_flag("--list", import_request.list, "Only list the bag's topics, their types and message counts");
  add_bag_topic_options(*import_bag, import_request.options.topics);
  std::int64_t import_epoch = 0;
  auto* import_epoch_option =
      import_bag
          ->add_option(
              "--epoch", import_epoch,
              "ROS time (s) of the dataset's t = 0 (default: the one fovx export-bag recorded, else the earliest stamp's whole second)")
          ->check(CLI::Range(std::int64_t{0}, fovx::rosbag_io::kLatestRosSecond));
  import_bag
      ->add_option("--pairing-window", import_request.options.pairing_window_s,
                   "How much older (s) than a fix its Imu and TwistStamped may be")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  add_quiet(*import_bag, import_request.quiet);

  fovx::cli::ExportBagRequest export_request;
  auto* export_bag = app.add_subcommand("export-bag", "A dataset as a ROS1 bag that plays in ROS tools (docs/rosbag.md)");
  export_bag->add_option("dataset", export_request.dataset_dir, "Dataset directory (docs/dataset.md)")->required();
  export_bag->add_option("-o,--output", export_request.output_bag, "The bag to write (.bag)")->required();
  add_bag_topic_options(*export_bag, export_request.options.topics);
  export_bag->add_option("--epoch", export_request.options.epoch_s, "ROS time (s) of the dataset's t = 0")
      ->capture_default_str()
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{4000000000}));
  add_quiet(*export_bag, export_request.quiet);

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
  if (*import_epoch_option) import_request.options.epoch_s = import_epoch;
  validate_request.out_dir = validate_out;
  map_request.clamping = !map_no_clamping;
  if (map_enu) map_request.frame = fovx::cli::MapFrame::enu;
  if (map_fusion) map_request.fusion = fusion_request;
  demo_request.out_dir = demo_out;
  if (*demo_short) demo_request.scans = demo_scans;
  if (*seed) simulate_request.options.seed = simulate_seed;
  if (*scans) simulate_request.options.max_scans = simulate_scans;
  if (*picture) simulate_request.options.picture_frame = simulate_picture;
  if (*fuse_at_frame) fuse_request.frame = fuse_frame;
  if (*fuse_at_time) fuse_request.time_s = fuse_time;
  if (*low) edges_request.low = edges_low;
  if (*high) edges_request.high = edges_high;
  try {
    if (*demo) return fovx::cli::run_demo(demo_request, std::cout, std::cerr);
    if (*eval) {
      if (eval_request.id.empty() && !eval_request.list) {
        std::cerr << "fovx eval: give a spec ID (or --list)\n";
        return 2;
      }
      return run_eval(eval_request);
    }
    if (*conform) return run_conform(vector_files, conform_id);
    if (*edges) return fovx::cli::run_edges(edges_request, std::cout, std::cerr);
    if (*trace) {
      if (trace_root.empty()) {
        std::cerr << "fovx trace: give --root DIR, a checkout holding spec/, src/ and tests/ (an installed fovx has no sources to trace)\n";
        return 2;
      }
      trace_request.root = trace_root;
      trace_request.html_dir = trace_html;
      trace_request.seed = trace_seed;
      return fovx::cli::run_trace(trace_request, std::cout, std::cerr);
    }
    if (*import_bag) {
      if (!import_request.list && !*import_out) {
        std::cerr << "fovx import-bag: give the dataset directory with -o (or --list)\n";
        return 2;
      }
      return fovx::cli::run_import_bag(import_request, std::cout, std::cerr);
    }
    if (*export_bag) return fovx::cli::run_export_bag(export_request, std::cout, std::cerr);
    if (*simulate) return fovx::cli::run_simulate(simulate_request, std::cout, std::cerr);
    if (*dataset_check) return fovx::cli::run_dataset_check(dataset_dir, std::cout, std::cerr);
    if (*calibrate) return fovx::cli::run_calibrate(calibrate_request, std::cout, std::cerr);
    if (*fuse) return fovx::cli::run_fuse(fuse_request, std::cout, std::cerr);
    if (*validate) return fovx::cli::run_validate(validate_request, std::cout, std::cerr);
    if (*map) {
      if (!map_view.empty()) return fovx::cli::run_map_view(map_view, map_request.output_bt, map_request.frame, std::cout, std::cerr);
      if (map_request.dataset_dir.empty()) {
        std::cerr << "fovx map: give a dataset directory (or --view MAP.bt)\n";
        return 2;
      }
      map_request.approach = fovx::cli::chosen_approach(map_choice);
      return fovx::cli::run_map(map_request, std::cout, std::cerr);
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
