#include "fovx/pipeline/frame_fusion.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "fovx/dataset/dataset_writer.hpp"
#include "fovx/dataset/frame_image.hpp"
#include "fovx/dataset/true_range_image.hpp"

namespace fovx {

cv::Mat laser_reach_mask(const ProjectedBuffer& projected, int width_px, int height_px, int radius_px) {
  cv::Mat reach(height_px, width_px, CV_8UC1, cv::Scalar(0));
  for (const ProjectedBeam& beam : projected.buffer) {
    const Vec2 q = full_resolution_pixel(beam.q_px, 1);
    cv::circle(reach, cv::Point(static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y()))), radius_px, cv::Scalar(255),
               cv::FILLED);
  }
  return reach;
}

FusedFrame fused_frame(const FrameFusionInputs& f, const dataset::CameraFrame& frame) {
  FusedFrame r;
  r.frame = frame.index;
  r.t_c_s = frame.t_exposure_s;
  r.grey = dataset::read_frame_image(frame.image, f.data.manifest.camera);
  const ExposureSnapshot e = exposure_snapshot(f.inputs, frame, r.grey);
  r.status = e.status;
  if (e.status == ExposureStatus::unusable_image || e.status == ExposureStatus::no_navigation) return r;
  r.snapshot = e.snapshot;
  r.T_o_from_c = e.T_o_from_c;
  const Camera& camera = f.data.manifest.camera;
  r.range_m = polygon_range_image(snapshot_polygons(r.snapshot.approximation).polygons, f.grid, camera.width_px, camera.height_px,
                                  f.inputs.snapshot.polygon.max_range_m);
  if (f.data.truth) {
    r.true_range_m =
        dataset::read_true_range_image(f.data.directory / dataset::true_range_image_path(frame.index), camera.width_px, camera.height_px);
    r.truth = compare_ranges(r.range_m, r.true_range_m,
                             laser_reach_mask(r.snapshot.projected, camera.width_px, camera.height_px, kLaserReachRadiusPx));
  }
  return r;
}

void add_to(FrameTotals& totals, const FusedFrame& r) {
  ++totals.status[exposure_status_name(r.status)];
  if (!r.truth) return;
  totals.truth.pixels += r.truth->pixels;
  totals.truth.covered += r.truth->covered;
  totals.truth.covered_beyond_laser += r.truth->covered_beyond_laser;
  totals.truth.against_sky += r.truth->against_sky;
  totals.truth.errors.add(r.truth->errors);
}

}  // namespace fovx
