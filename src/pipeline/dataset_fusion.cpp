#include "fovx/pipeline/dataset_fusion.hpp"

#include <chrono>

#include "fovx/edges/preprocessing.hpp"

namespace fovx {

const char* exposure_status_name(ExposureStatus status) {
  switch (status) {
    case ExposureStatus::made: return "made";
    case ExposureStatus::no_scan: return "no_scan";
    case ExposureStatus::tail_too_short: return "tail_too_short";
    case ExposureStatus::unusable_image: return "unusable_image";
    case ExposureStatus::no_navigation: return "no_navigation";
  }
  return "";
}

ExposureSnapshot exposure_snapshot(const DatasetFusionInputs& inputs, const dataset::CameraFrame& frame, const cv::Mat& grey) {
  ExposureSnapshot r;
  if (!image_usability(grey).usable) {
    r.status = ExposureStatus::unusable_image;
    return r;
  }
  const double t_c = frame.t_exposure_s;
  if (inputs.navigation.solution_for(t_c) == nullptr) {
    r.status = ExposureStatus::no_navigation;
    return r;
  }
  const cv::Mat edges = preprocess_camera_image(grey).canny.edges;
  const auto T_c_from_o = transform_c_from_o_at(inputs.navigation, inputs.T_b_from_c, t_c);
  r.T_o_from_c = T_c_from_o.inverse();
  r.snapshot =
      make_snapshot(edges, buffered_scans_at(inputs.scans, t_c, inputs.buffer), T_c_from_o, inputs.data.manifest.camera, inputs.snapshot);
  r.status = r.snapshot.status == SnapshotStatus::made      ? ExposureStatus::made
             : r.snapshot.status == SnapshotStatus::no_scan ? ExposureStatus::no_scan
                                                            : ExposureStatus::tail_too_short;
  return r;
}

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

void add_sampling(FusedMapStatistics& s, const SnapshotRays& rays) {
  s.point_rays += static_cast<long long>(rays.rays.size());
  s.no_laser_distance += rays.no_laser_distance;
  s.directions += rays.sampling.directions;
  s.no_polygon += rays.sampling.no_polygon;
  s.grazing += rays.sampling.grazing;
  s.far += rays.sampling.far;
}

}  // namespace

FusedMapStatistics fuse_dataset_into_map(const DatasetFusionInputs& inputs, const FusedMapParameters& setting,
                                         const FrameImageSource& image_of, FreeMarkingMapper& mapper, const FusionObservers& observers) {
  std::vector<double> scan_ends, exposures;
  for (const ScanRays& scan : inputs.scans) scan_ends.push_back(scan.t_end_s);
  for (const dataset::CameraFrame& frame : inputs.data.frames) exposures.push_back(frame.t_exposure_s);
  FusedMapStatistics s;
  for (const FusionEvent& event : fusion_events(scan_ends, exposures)) {
    const auto started = Clock::now();
    if (event.kind == FusionEventKind::scan) {
      const ScanRays& scan = inputs.scans[static_cast<std::size_t>(event.index)];
      mapper.add_scan(scan);
      s.times.laser_s += seconds_since(started);
      if (observers.after_scan) observers.after_scan(scan, mapper.map());
      continue;
    }
    const dataset::CameraFrame& frame = inputs.data.frames[static_cast<std::size_t>(event.index)];
    const ExposureSnapshot e = exposure_snapshot(inputs, frame, image_of(frame));
    ++s.exposures[exposure_status_name(e.status)];
    const auto competitive = Clock::now();
    s.times.cooperative_s += std::chrono::duration<double>(competitive - started).count();
    SnapshotRays rays;
    if (e.status == ExposureStatus::made) {
      rays = approximated_point_rays(e.snapshot, SnapshotInputs{inputs.data.manifest.camera, e.T_o_from_c, setting.laser, inputs.snapshot},
                                     setting.model);
      s.outside_tree += integrate_snapshot_rays(mapper.map(), rays.rays, setting.model);
      add_sampling(s, rays);
    }
    s.times.competitive_s += seconds_since(competitive);
    if (observers.after_exposure) observers.after_exposure(frame, e, rays, mapper.map());
  }
  return s;
}

}  // namespace fovx
