// The whole calibration on the simulated calib-target dataset: the corners the camera sees, and the
// mounting solved from 30 views against the truth the simulator knows.
#include <unistd.h>
#include <catch2/catch.hpp>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "fovx/calibration/calibration_errors.hpp"
#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/geometry/rotation.hpp"
#include "fovx/pipeline/dataset_calibration.hpp"
#include "fovx/sensors/camera_model.hpp"
#include "fovx/sim/simulation.hpp"

using namespace fovx;

namespace {

namespace fs = std::filesystem;

struct SimulatedCalibration {
  sim::Scenario scenario;
  dataset::Dataset data;
  std::vector<cv::Mat> images;
};

const SimulatedCalibration& simulated() {
  static const SimulatedCalibration s = [] {
    SimulatedCalibration out;
    // One directory per process: ctest runs the test cases of this file in parallel processes.
    const fs::path dir = fs::temp_directory_path() / ("fovx_dataset_calibration_test_" + std::to_string(getpid()));
    fs::remove_all(dir);
    out.scenario = sim::prepared_scenario(sim::load_scenario(FOVX_SOURCE_DIR "/fixtures/scenarios/calib-target.json"), {});
    sim::simulate_dataset(out.scenario, {}, dir);
    dataset::DatasetReport report;
    out.data = dataset::read_dataset(dir, report);
    for (const auto& f : out.data.frames) out.images.push_back(cv::imread(f.image.string(), cv::IMREAD_GRAYSCALE));
    fs::remove_all(dir);
    return out;
  }();
  return s;
}

}  // namespace

// The simulator casts one ray per pixel, so its edges are aliased: corners within 1.5 px, not the
// fraction of a pixel the anti-aliased drawings of image_target_test.cpp give.
TEST_CASE("the simulated frames give the target's corners within 1.5 px of their true projections",
          "[ALG-target-image-corners][analytic]") {
  const auto& s = simulated();
  const auto& target = s.scenario.scene.targets.front();
  const auto& camera = s.data.manifest.camera;
  const DistortionCoefficients k = camera.distortion_px();
  const Mat3 K = camera.camera_matrix();
  int found = 0;
  for (std::size_t f = 0; f < s.images.size(); ++f) {
    std::string why;
    const auto corners = image_target_corners(s.images[f], k, Vec2(camera.cx_px, camera.cy_px), CornerSearch{}, why);
    if (!corners) {
      WARN("frame " << f << ": " << why);
      continue;
    }
    ++found;
    const Mat4 T_o_from_c = transform_o_from_b(s.data.truth->exposures[f].pose_b) * s.data.truth->T_b_from_c;
    const Mat34 P = projection_matrix(K, T_o_from_c);
    const auto truth = [&](double x, double y) { return *project_world_point(P, transform_point(target.T_o_from_t, Vec3(x, y, 0))); };
    INFO("frame " << f);
    CHECK((corners->a_px - truth(0, target.height_m)).norm() < 1.5);
    CHECK((corners->b_px - truth(-0.5 * target.base_m, 0)).norm() < 1.5);
    CHECK((corners->c_px - truth(0.5 * target.base_m, 0)).norm() < 1.5);
  }
  CHECK(found >= 28);
}

TEST_CASE("calibrating the simulated dataset recovers the true mounting better than the nominal one", "[calibration][analytic]") {
  const auto& s = simulated();
  const DatasetCalibration c = calibrate_dataset(s.data, s.images);
  REQUIRE(c.result);
  int used = 0;
  for (const auto& p : c.pairs) used += p.view ? 1 : 0;
  CHECK(used >= 26);
  const CalibrationErrors e = calibration_errors(c.result->T_c_from_l, s.data.truth->T_c_from_l);
  INFO("off by " << e.translation_norm_m << " m and " << e.rotation_angle_deg << " deg; rms " << c.result->rms_residual_px << " px");
  CHECK(e.translation_norm_m < 0.02);
  CHECK(e.rotation_angle_deg < 1.0);
  CHECK_FALSE(c.result->likely_local_minimum);
}

TEST_CASE("a camera mounted upside down: the data pair the legs against the upright guess", "[ALG-leg-pairing][ERR-3.6][analytic]") {
  // The same dataset as if the camera were turned by 180° about its optical axis: every image rotated
  // by 180°, the principal point mirrored (u' = w − 1 − u), both mountings turned by R_z(π) (x' = −x,
  // y' = −y). The radial distortion about the principal point is unchanged. The upright labels now put
  // a base corner on top and swap left and right; the pairing must find the apex below and E on the
  // leg to the (now) right corner.
  const auto& s = simulated();
  dataset::Dataset flipped = s.data;
  auto& camera = flipped.manifest.camera;
  camera.cx_px = camera.width_px - 1 - camera.cx_px;
  camera.cy_px = camera.height_px - 1 - camera.cy_px;
  const Mat4 turn = homogeneous_transform(rotation_z(M_PI), Vec3::Zero());
  flipped.manifest.T_c_from_l = turn * s.data.manifest.T_c_from_l;
  std::vector<cv::Mat> images;
  for (const cv::Mat& image : s.images) {
    cv::Mat rotated;
    cv::rotate(image, rotated, cv::ROTATE_180);
    images.push_back(rotated);
  }
  const DatasetCalibration c = calibrate_dataset(flipped, images);
  REQUIRE(c.result);
  int used = 0;
  for (const auto& p : c.pairs) {
    if (!p.view) continue;
    ++used;
    INFO("scan " << p.scan);
    CHECK_FALSE(p.legs_relabelled.empty());
    CHECK(p.view->a_px.y() > std::max(p.view->b_px.y(), p.view->c_px.y()));  // the apex is the lowest corner
    CHECK(p.view->b_px.x() > p.view->c_px.x());                              // E, left of the laser, is right in the turned image
  }
  CHECK(used >= 26);
  CHECK(c.pairing_stable);
  const CalibrationErrors e = calibration_errors(c.result->T_c_from_l, turn * s.data.truth->T_c_from_l);
  CHECK(e.translation_norm_m < 0.02);
  CHECK(e.rotation_angle_deg < 1.0);
}
