#include "fovx/cli/bag_commands.hpp"

#include <ostream>

#include "fovx/cli/dataset_input.hpp"
#include "fovx/cli/progress_report.hpp"
#include "fovx/cli/simulate_command.hpp"

namespace fovx::cli {
namespace {

void print_topics(const std::string& bag, std::ostream& out) {
  out << bag << ":\n";
  for (const rosbag_io::TopicListing& t : rosbag_io::bag_topics(bag)) {
    out << "  " << t.topic << "  " << t.type << "  " << t.messages << (t.messages == 1 ? " message\n" : " messages\n");
  }
}

void print_import(const rosbag_io::ImportSummary& s, const ImportBagRequest& request, std::ostream& out) {
  out << "fovx import-bag: " << s.scans << " scans, " << s.frames << " camera frames, " << s.navigation << " navigation solutions into "
      << request.output_dir << " (dataset time = ROS time - " << s.epoch_s << " s)\n";
  out << "  manifest: "
      << (s.manifest_from_bag ? "from the bag's " + request.options.topics.dataset + " (written by fovx export-bag)"
                              : "from CameraInfo and LaserScan; the mounting is unknown (identity): calibrate it")
      << "\n";
  const auto note = [&out](long long n, const char* what) {
    if (n > 0) out << "  " << n << " " << what << "\n";
  };
  note(s.readings_outside_limits, "finite ranges outside [range_min, range_max] became nan (REP-117)");
  note(s.intensities_replaced, "negative or non-finite intensities became 0");
  note(s.fixes_without_solution, "fixes without a solution (status NO_FIX) skipped");
  note(s.fixes_unpaired, "fixes without an Imu and a TwistStamped within the pairing window skipped");
  note(s.publications_before_validity, "solutions recorded before their stamp: published at the stamp");
}

}  // namespace

int run_import_bag(const ImportBagRequest& request, std::ostream& out, std::ostream& err) {
  if (request.list) {
    print_topics(request.bag, out);
    return 0;
  }
  ProgressReport progress(err, "fovx import-bag", request.quiet);
  const rosbag_io::ImportSummary summary = rosbag_io::import_bag(request.bag, request.output_dir, request.options, std::ref(progress));
  print_import(summary, request, out);
  return run_dataset_check(request.output_dir, out, err);
}

int run_export_bag(const ExportBagRequest& request, std::ostream& out, std::ostream& err) {
  const dataset::Dataset data = consumed_dataset(request.dataset_dir, "fovx export-bag", DamagedRows::refuse, err);
  ProgressReport progress(err, "fovx export-bag", request.quiet);
  const rosbag_io::ExportSummary s = rosbag_io::export_bag(data, request.output_bag, request.options, std::ref(progress));
  out << "fovx export-bag: wrote " << request.output_bag << ": " << s.scans << " scans, " << s.frames << " camera frames, " << s.navigation
      << " navigation solutions (ROS time = dataset time + " << request.options.epoch_s << " s)\n";
  return 0;
}

}  // namespace fovx::cli
