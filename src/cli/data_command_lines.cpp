// The commands that make, check and convert datasets (docs/dataset.md, docs/simulator.md,
// docs/rosbag.md): fovx simulate, fovx dataset check, fovx import-bag and fovx export-bag.

#include <memory>

#include "fovx/cli/bag_commands.hpp"
#include "fovx/cli/command_line.hpp"
#include "fovx/cli/data_directory.hpp"
#include "fovx/cli/simulate_command.hpp"
#include "fovx/rosbag/bag_time.hpp"

namespace fovx::cli {
namespace {

// The topics of fovx import-bag and export-bag (rosbag/bag_topics.hpp), each with its default.
void add_bag_topic_options(CLI::App& command, rosbag_io::BagTopics& topics) {
  command.add_option("--scan-topic", topics.scan, "sensor_msgs/LaserScan")->capture_default_str();
  command.add_option("--image-topic", topics.image, "sensor_msgs/Image (mono8; rgb8, bgr8, rgba8, bgra8 converted to grey)")
      ->capture_default_str();
  command.add_option("--camera-info-topic", topics.camera_info, "sensor_msgs/CameraInfo (plumb_bob)")->capture_default_str();
  command.add_option("--fix-topic", topics.fix, "sensor_msgs/NavSatFix")->capture_default_str();
  command.add_option("--imu-topic", topics.imu, "sensor_msgs/Imu (orientation, body rates, specific force)")->capture_default_str();
  command.add_option("--velocity-topic", topics.velocity, "geometry_msgs/TwistStamped, ENU velocity")->capture_default_str();
  command.add_option("--dataset-topic", topics.dataset, "std_msgs/String: the manifest fovx export-bag records")->capture_default_str();
}

// The simulate arguments whose absence means "the scenario's own".
struct SimulateArguments {
  SimulateRequest request;
  std::uint64_t seed = 0;
  int scans = 0;
  int picture_frame = 0;
};

struct ImportBagArguments {
  ImportBagRequest request;
  std::int64_t epoch_s = 0;
};

}  // namespace

CommandLine simulate_command_line(CLI::App& app) {
  auto arguments = std::make_shared<SimulateArguments>();
  SimulateRequest& request = arguments->request;
  auto* simulate = app.add_subcommand("simulate", "Simulate a scenario into a dataset (docs/simulator.md, docs/dataset.md)");
  simulate
      ->add_option("scenario", request.scenario,
                   "Scenario name (meadow, calib-target, extent, …: a file NAME.json in --scenario-dir) or a scenario file")
      ->required();
  simulate->add_option("--scenario-dir", request.scenario_dir, "Where scenario names are looked up")
      ->default_str(scenario_directory().string());
  simulate->add_option("-o,--output", request.output_dir, "Dataset directory to write")->required();
  auto* seed = simulate->add_option("--seed", arguments->seed, "Random seed (default: the scenario's)");
  auto* scans =
      simulate->add_option("--scans", arguments->scans, "Keep only the first K scans (or target views)")->check(CLI::PositiveNumber);
  auto* picture =
      simulate->add_option("--picture-frame", arguments->picture_frame, "Also write pictures/: this frame with its scan, and a top view")
          ->check(CLI::NonNegativeNumber);
  simulate->add_option("--threads", request.options.threads, "Worker threads (default: all cores)");
  add_quiet(*simulate, request.quiet);
  return {simulate, [arguments, seed, scans, picture](std::ostream& out, std::ostream& err) {
            SimulateRequest given = arguments->request;
            if (*seed) given.options.seed = arguments->seed;
            if (*scans) given.options.max_scans = arguments->scans;
            if (*picture) given.options.picture_frame = arguments->picture_frame;
            return run_simulate(given, out, err);
          }};
}

CommandLine dataset_check_command_line(CLI::App& app) {
  auto directory = std::make_shared<std::string>();
  auto* dataset = app.add_subcommand("dataset", "Work with datasets (docs/dataset.md)");
  dataset->require_subcommand(1);
  auto* check = dataset->add_subcommand("check", "Check a dataset; report every problem with file and line");
  check->add_option("directory", *directory, "Dataset directory")->required();
  return {check, [directory](std::ostream& out, std::ostream& err) { return run_dataset_check(*directory, out, err); }};
}

CommandLine import_bag_command_line(CLI::App& app) {
  auto arguments = std::make_shared<ImportBagArguments>();
  ImportBagRequest& request = arguments->request;
  auto* import_bag = app.add_subcommand(
      "import-bag", "A ROS1 bag as a dataset (docs/rosbag.md): LaserScan, Image, CameraInfo, NavSatFix + Imu + TwistStamped");
  import_bag->add_option("bag", request.bag, "The bag (.bag)")->required();
  auto* output = import_bag->add_option("-o,--output", request.output_dir, "Dataset directory to write");
  import_bag->add_flag("--list", request.list, "Only list the bag's topics, their types and message counts");
  add_bag_topic_options(*import_bag, request.options.topics);
  auto* epoch =
      import_bag
          ->add_option(
              "--epoch", arguments->epoch_s,
              "ROS time (s) of the dataset's t = 0 (default: the one fovx export-bag recorded, else the earliest stamp's whole second)")
          ->check(CLI::Range(std::int64_t{0}, rosbag_io::kLatestRosSecond));
  import_bag
      ->add_option("--pairing-window", request.options.pairing_window_s, "How much older (s) than a fix its Imu and TwistStamped may be")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  add_quiet(*import_bag, request.quiet);
  return {import_bag, [arguments, output, epoch](std::ostream& out, std::ostream& err) {
            ImportBagRequest given = arguments->request;
            if (*epoch) given.options.epoch_s = arguments->epoch_s;
            if (!given.list && !*output) {
              err << "fovx import-bag: give the dataset directory with -o (or --list)\n";
              return 2;
            }
            return run_import_bag(given, out, err);
          }};
}

CommandLine export_bag_command_line(CLI::App& app) {
  auto request = std::make_shared<ExportBagRequest>();
  auto* export_bag = app.add_subcommand("export-bag", "A dataset as a ROS1 bag that plays in ROS tools (docs/rosbag.md)");
  export_bag->add_option("dataset", request->dataset_dir, "Dataset directory (docs/dataset.md)")->required();
  export_bag->add_option("-o,--output", request->output_bag, "The bag to write (.bag)")->required();
  add_bag_topic_options(*export_bag, request->options.topics);
  export_bag->add_option("--epoch", request->options.epoch_s, "ROS time (s) of the dataset's t = 0")
      ->capture_default_str()
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{4000000000}));
  add_quiet(*export_bag, request->quiet);
  return {export_bag, [request](std::ostream& out, std::ostream& err) { return run_export_bag(*request, out, err); }};
}

}  // namespace fovx::cli
