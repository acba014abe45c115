// One frame fused as `fovx fuse` shows it (pipeline/frame_fusion.hpp): the laser's reach by hand, and a
// frame of the meadow against what its parts say on their own.
#include <catch2/catch.hpp>
#include <cmath>

#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/fusion/snapshot.hpp"
#include "fovx/pipeline/frame_fusion.hpp"
#include "support/meadow12.hpp"

using namespace fovx;

namespace {

ProjectedBuffer buffer_at(const std::vector<Vec2>& q_edge_px) {
  ProjectedBuffer b;
  for (const Vec2& q : q_edge_px) b.buffer.push_back(ProjectedBeam{Vec3::Zero(), Vec3::Zero(), q, 10.0, 0, 0});
  return b;
}

}  // namespace

TEST_CASE("the laser's reach is a disc about each point's full-resolution pixel, twice its edge-image pixel", "[pipeline]") {
  // Edge pixel (10, 7) of the half-resolution edge image sits on full-resolution pixel (20, 14).
  const cv::Mat reach = laser_reach_mask(buffer_at({{10.0, 7.0}}), 64, 48, kLaserReachRadiusPx);
  REQUIRE(reach.size() == cv::Size(64, 48));
  REQUIRE(reach.type() == CV_8UC1);
  for (int v = 0; v < 48; ++v) {
    for (int u = 0; u < 64; ++u) {
      const double d = std::hypot(u - 20.0, v - 14.0);
      INFO("pixel (" << u << ", " << v << ")");
      if (d <= 1.0) CHECK(reach.at<unsigned char>(v, u) == 255);
      if (d >= kLaserReachRadiusPx + 1.0) CHECK(reach.at<unsigned char>(v, u) == 0);
    }
  }
  CHECK(cv::countNonZero(laser_reach_mask(buffer_at({}), 64, 48, kLaserReachRadiusPx)) == 0);
  // A point off the image marks nothing and fails nothing.
  CHECK(cv::countNonZero(laser_reach_mask(buffer_at({{-50.0, 200.0}}), 64, 48, kLaserReachRadiusPx)) == 0);
}

TEST_CASE("a fused frame of the meadow is its exposure's snapshot, with the range image and the truth's comparison", "[pipeline]") {
  dataset::DatasetReport report;
  const dataset::Dataset data = dataset::read_dataset(test::meadow_12_directory(), report);
  REQUIRE(report.ok());
  const std::optional<NavigationHistory> navigation = navigation_history(data);
  REQUIRE(navigation);
  RayCounts readings;
  const std::vector<ScanRays> scans = dataset_scan_rays(data, readings);
  const SnapshotParameters snapshot = snapshot_parameters_for(inverse_model_presets::laser_hit_p08());
  const FrameFusionInputs f{
      data, readings,
      DatasetFusionInputs{data, scans, *navigation, Transform<frame::b, frame::c>::from_matrix(data.manifest.T_b_from_c, "T_b_from_c"),
                          snapshot, LaserBufferParameters{9}},
      pixel_grid(data.manifest.camera)};
  REQUIRE_FALSE(data.frames.empty());
  FrameTotals totals;
  int made = 0;
  for (const dataset::CameraFrame& frame : data.frames) {
    const FusedFrame r = fused_frame(f, frame);
    add_to(totals, r);
    CHECK(r.frame == frame.index);
    CHECK(r.t_c_s == frame.t_exposure_s);
    // The status is the one the dataset's fusion gives the exposure.
    CHECK(r.status == exposure_snapshot(f.inputs, frame, r.grey).status);
    if (r.status != ExposureStatus::made) continue;
    ++made;
    CHECK(r.range_m.size() == cv::Size(data.manifest.camera.width_px, data.manifest.camera.height_px));
    REQUIRE(r.truth);
    CHECK(r.truth->pixels == static_cast<long long>(data.manifest.camera.width_px) * data.manifest.camera.height_px);
    CHECK(r.truth->covered <= r.truth->pixels);
    CHECK(r.truth->covered_beyond_laser <= r.truth->covered);
  }
  CHECK(made > 0);
  long long counted = 0;
  for (const auto& [name, n] : totals.status) counted += n;
  CHECK(counted == static_cast<long long>(data.frames.size()));
  CHECK(totals.status["made"] == made);
}
