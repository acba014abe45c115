#include "fovx/sim/simulation.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "fovx/core/file_error.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/dataset/dataset_directory.hpp"
#include "fovx/dataset/dataset_writer.hpp"
#include "fovx/dataset/true_range_image.hpp"
#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/sim/parallel_for.hpp"
#include "fovx/sim/pictures.hpp"

namespace fovx::sim {
namespace {

namespace fs = std::filesystem;

// Independent noise streams of one run.
enum Stream : std::uint64_t { kScans = 1, kFrames = 2, kNavigation = 3, kTargetViews = 4 };

void report(const Progress& progress, const std::string& stage, int done, int total) {
  if (progress) progress(stage, done, total);
}

dataset::Manifest manifest_of(const Scenario& s) {
  dataset::Manifest m;
  m.name = s.name;
  m.description = s.description;
  m.origin = s.origin;
  m.laser = dataset::LaserDescription{s.laser_model,
                                      s.laser.beam_count,
                                      s.laser.first_beam_angle_rad,
                                      s.laser.angular_step_rad,
                                      s.laser.beam_time_increment_s,
                                      1.0 / s.laser.scan_rate_hz,
                                      s.laser.min_range_m,
                                      s.laser.max_range_m};
  m.camera_model = s.camera_model;
  m.camera = s.camera;
  m.T_b_from_c = s.nominal.T_b_from_c;
  m.T_c_from_l = s.nominal.T_c_from_l;
  m.has_truth = true;
  return m;
}

dataset::LaserScan recorded(const SimulatedScan& scan, int index, double beam_dt_s) {
  dataset::LaserScan out{index, scan.t_start_s, beam_dt_s, {}, {}};
  for (const BeamReading& r : scan.readings) {
    out.ranges_m.push_back(r.range_m);
    out.intensities.push_back(r.intensity);
  }
  return out;
}

void add_beam_truth(const SimulatedScan& scan, int index, double beam_dt_s, dataset::Truth& truth) {
  for (std::size_t i = 0; i < scan.readings.size(); ++i) {
    truth.beams.push_back(dataset::BeamTruth{index, static_cast<int>(i), scan.t_start_s + static_cast<double>(i) * beam_dt_s,
                                             scan.beam_poses_b[i], scan.true_ranges_m[i]});
  }
}

std::vector<dataset::NavigationRecord> navigation_records(const Scenario& s) {
  Rng rng(derived_seed(s.seed, kNavigation, 0));
  std::vector<dataset::NavigationRecord> out;
  for (const PublishedSolution& p : simulate_navigation(s.trajectory, s.navigation, rng)) {
    out.push_back(dataset::NavigationRecord{p.t_publish_s, geodetic_from_ned(s.origin, p.solution.t_o_b_m), p.solution});
  }
  return out;
}

}  // namespace

Scenario prepared_scenario(const Scenario& scenario, const SimulationOptions& options) {
  Scenario s = scenario;
  if (options.seed) s.seed = *options.seed;
  const std::optional<int> max_scans = options.max_scans ? options.max_scans : scenario.scan_limit;
  if (s.target_views) {
    if (max_scans) s.target_views->count = std::min(s.target_views->count, *max_scans);
    s.trajectory.duration_s = s.target_views->count * s.target_views->dwell_s;
    Rng rng(derived_seed(s.seed, kTargetViews, 0));
    resolve_target_views(s, rng);
  } else if (max_scans) {
    if (s.trajectory.is_flight) {
      s.trajectory.duration_s = std::min(s.trajectory.duration_s, *max_scans / s.laser.scan_rate_hz);
    } else if (static_cast<int>(s.trajectory.stations.size()) > *max_scans) {
      s.trajectory.stations.resize(static_cast<std::size_t>(*max_scans));
      s.trajectory.duration_s = s.trajectory.station_dwell_s * *max_scans;
    }
  }
  return s;
}

std::vector<SimulatedScan> simulate_scans(const Scenario& s, unsigned threads, const Progress& progress) {
  const std::vector<double> starts = scan_start_times(s);
  std::vector<SimulatedScan> scans(starts.size());
  const Mat4 T_b_from_l = s.truth.T_b_from_l();
  const PoseAt pose_at = [&](double t) { return true_pose_at(s.trajectory, t); };
  const int total = static_cast<int>(starts.size());
  parallel_for(
      total, threads,
      [&](int k) {
        Rng rng(derived_seed(s.seed, kScans, static_cast<std::uint64_t>(k)));
        scans[static_cast<std::size_t>(k)] = simulate_scan(s.scene, s.laser, pose_at, T_b_from_l, starts[static_cast<std::size_t>(k)], rng);
      },
      [&](int done) { report(progress, "laser scans", done, total); });
  return scans;
}

namespace {

// The whole dataset into staging; directory is where it will live (the pictures' paths name it).
SimulationSummary write_simulation(const Scenario& s, const SimulationOptions& options, const fs::path& staging, const fs::path& directory,
                                   const Progress& progress) {
  const std::vector<double> exposures = exposure_times(s);
  dataset::Dataset data;
  data.manifest = manifest_of(s);
  dataset::Truth truth;
  truth.T_b_from_c = s.truth.T_b_from_c;
  truth.T_c_from_l = s.truth.T_c_from_l;

  const std::vector<SimulatedScan> scans = simulate_scans(s, options.threads, progress);
  for (std::size_t k = 0; k < scans.size(); ++k) {
    data.scans.push_back(recorded(scans[k], static_cast<int>(k), s.laser.beam_time_increment_s));
    add_beam_truth(scans[k], static_cast<int>(k), s.laser.beam_time_increment_s, truth);
  }

  const std::vector<Vec3> rays_c = pixel_rays_c(s.camera);
  fs::create_directories(staging / "camera");
  const int total = static_cast<int>(exposures.size());
  parallel_for(
      total, options.threads,
      [&](int k) {
        Rng rng(derived_seed(s.seed, kFrames, static_cast<std::uint64_t>(k)));
        const Mat4 T_o_from_c = transform_o_from_b(true_pose_at(s.trajectory, exposures[static_cast<std::size_t>(k)])) * s.truth.T_b_from_c;
        const RenderedExposure exposure = render_exposure(s.scene, s.camera, s.camera_sim, rays_c, T_o_from_c, rng);
        const fs::path file = staging / "camera" / dataset::frame_image_name(k);
        if (!cv::imwrite(file.string(), exposure.image)) throw FileError(file, 0, "", "cannot be written");
        dataset::write_true_range_image(staging / dataset::true_range_image_path(k), exposure.range_m);
      },
      [&](int done) { report(progress, "camera frames", done, total); });
  for (int k = 0; k < total; ++k) {
    const double t_s = exposures[static_cast<std::size_t>(k)];
    data.frames.push_back(dataset::CameraFrame{k, t_s, {}});
    truth.exposures.push_back(dataset::ExposureTruth{k, t_s, true_pose_at(s.trajectory, t_s)});
  }

  data.navigation = navigation_records(s);
  report(progress, "writing tables", 0, 1);
  dataset::write_dataset_tables(staging, data);
  dataset::write_truth(staging, truth, s.scene_json);
  report(progress, "writing tables", 1, 1);

  SimulationSummary summary{static_cast<int>(data.scans.size()), total, static_cast<int>(data.navigation.size()), s.seed, {}};
  if (options.picture_frame) {
    for (const fs::path& p : write_pictures(s, scans, exposures, *options.picture_frame, staging)) {
      summary.pictures.push_back(directory / fs::relative(p, staging));
    }
  }
  return summary;
}

}  // namespace

SimulationSummary simulate_dataset(const Scenario& s, const SimulationOptions& options, const fs::path& directory,
                                   const Progress& progress) {
  const std::size_t frames = exposure_times(s).size();
  if (options.picture_frame && (*options.picture_frame < 0 || *options.picture_frame >= static_cast<int>(frames))) {
    throw InvalidArgument("picture_frame", "must lie in [0, " + std::to_string(frames) + ") for this scenario");
  }
  SimulationSummary summary;
  dataset::write_dataset_directory(directory,
                                   [&](const fs::path& staging) { summary = write_simulation(s, options, staging, directory, progress); });
  return summary;
}

}  // namespace fovx::sim
