// Benchmark of the cooperative fusion (§4.3–4.4): the time per camera frame of the whole snapshot on a
// dataset, by stage, single thread. Not a test: it measures. Each figure is the median over the frames;
// the fusion's own stages are also given as a ratio to the camera preprocessing of §4.3.1 measured on the
// same frames in the same run, which any implementation of the chapter must run too.
//
// Usage: fovx_bench_fuse DATASET [every]   (every: use every k-th frame, default 1)
//   e.g. build/release/src/fovx simulate meadow -o /tmp/meadow && build/release/tools/bench/fovx_bench_fuse /tmp/meadow

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "bench_cli.hpp"
#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/edges/preprocessing.hpp"
#include "fovx/fusion/snapshot.hpp"
#include "fovx/io/heap_policy.hpp"
#include "fovx/pipeline/dataset_rays.hpp"
#include "fovx/sensors/inverse_sensor_model.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

struct StageTimes {
  std::vector<double> preprocessing, projection, segmentation, surfaces, total;
};

}  // namespace

int main(int argc, char** argv) {
  std::string dataset_dir;
  int every = 1;
  CLI::App app{"The cooperative fusion's time per camera frame, by stage, single thread"};
  app.add_option("dataset", dataset_dir, "Dataset directory")->required();
  app.add_option("every", every, "Use every k-th frame")->check(CLI::PositiveNumber)->capture_default_str();
  if (const auto status = fovx::bench::parse_failure(app, argc, argv)) return *status;
  cv::setNumThreads(1);
  fovx::keep_freed_memory_for_reuse();
  fovx::dataset::DatasetReport report;
  const fovx::dataset::Dataset data = fovx::dataset::read_dataset(dataset_dir, report);
  const auto navigation = fovx::navigation_history(data);
  if (!report.ok() || !navigation || data.frames.empty()) {
    std::fprintf(stderr, "fovx_bench_fuse: %s: not a dataset with frames and navigation\n", dataset_dir.c_str());
    return 2;
  }
  fovx::RayCounts counts;
  const std::vector<fovx::ScanRays> scans = fovx::dataset_scan_rays(data, counts);
  const fovx::Camera& camera = data.manifest.camera;
  const fovx::Camera edge_camera = fovx::camera_at_pyramid_level(camera, 1);
  const auto T_b_from_c = fovx::Transform<fovx::frame::b, fovx::frame::c>::from_matrix(data.manifest.T_b_from_c, "T_b_from_c");
  const fovx::SnapshotParameters parameters = fovx::snapshot_parameters_for(fovx::inverse_model_presets::laser_hit_p08());

  StageTimes t;
  int planes = 0, snapshots = 0;
  for (std::size_t k = 0; k < data.frames.size(); k += static_cast<std::size_t>(every)) {
    const fovx::dataset::CameraFrame& frame = data.frames[k];
    const cv::Mat grey = cv::imread(frame.image.string(), cv::IMREAD_GRAYSCALE);
    if (grey.empty() || navigation->solution_for(frame.t_exposure_s) == nullptr) continue;
    auto start = Clock::now();
    const cv::Mat edges = fovx::preprocess_camera_image(grey).canny.edges;
    const double preprocessing = ms_since(start);
    start = Clock::now();
    const auto buffer = fovx::buffered_scans_at(scans, frame.t_exposure_s, fovx::LaserBufferParameters{});
    const auto T_c_from_o = fovx::transform_c_from_o_at(*navigation, T_b_from_c, frame.t_exposure_s);
    const fovx::ProjectedBuffer projected = fovx::projected_buffer(buffer, T_c_from_o, edge_camera);
    const double projection = ms_since(start);
    start = Clock::now();
    const auto segmentation = fovx::segmentation_of(edges, projected, edge_camera, parameters);
    const double segmenting = ms_since(start);
    if (!segmentation) continue;
    start = Clock::now();
    const fovx::SurfaceApproximation surfaces = fovx::surface_approximation(*segmentation, projected, camera, parameters);
    const double surfacing = ms_since(start);
    planes += static_cast<int>(surfaces.planes.size());
    ++snapshots;
    t.preprocessing.push_back(preprocessing);
    t.projection.push_back(projection);
    t.segmentation.push_back(segmenting);
    t.surfaces.push_back(surfacing);
    t.total.push_back(preprocessing + projection + segmenting + surfacing);
  }
  std::printf("dataset %s: %d snapshots (every %d. frame), %.1f planes per snapshot, single thread\n", dataset_dir.c_str(), snapshots,
              every, snapshots > 0 ? static_cast<double>(planes) / snapshots : 0.0);
  std::printf(
      "median ms per frame: preprocessing (§4.3.1) %.2f, buffer+projection %.2f, segmentation %.2f, "
      "points+planes+polygons %.2f; whole snapshot %.2f (target 10 ms at 640x480)\n",
      median(t.preprocessing), median(t.projection), median(t.segmentation), median(t.surfaces), median(t.total));
  const double fusion = median(t.projection) + median(t.segmentation) + median(t.surfaces);
  std::printf("fusion stages / camera preprocessing (baseline, same frames, same run): %.2f\n",
              median(t.preprocessing) > 0 ? fusion / median(t.preprocessing) : 0.0);
  return 0;
}
