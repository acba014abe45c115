// The camera simulator: pixel rays through the lens model, and a rendered ground and sky by hand.
#include <catch2/catch.hpp>
#include <cmath>
#include <rapidcheck.h>
#include <rapidcheck/catch.h>

#include "dataset/true_range_image.hpp"
#include "geometry/rigid_transform.hpp"
#include "sensors/camera_model.hpp"
#include "sim/camera_simulator.hpp"
#include "support/cameras.hpp"
#include "support/geometry_generators.hpp"

namespace {

using namespace fovx;
using namespace fovx::sim;

Camera small_camera() { return test::pinhole_camera(64, 48, 58.0); }

CameraSimConfig noiseless() {
  CameraSimConfig e;
  e.pixel_noise_grey = 0.0;
  return e;
}

// The camera looks north and level from 2 m above the ground: c's z = north, x = east, y = down.
Mat4 level_camera_looking_north() {
  Mat3 R_o_from_c;
  R_o_from_c << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  return homogeneous_transform(R_o_from_c, Vec3(0, 0, -2));
}

}  // namespace

TEST_CASE("without distortion a pixel's ray is K⁻¹·(u, v, 1) normalised", "[sim][analytic]") {
  const Camera c = small_camera();
  const auto rays = pixel_rays_c(c);
  REQUIRE(rays.size() == 64u * 48u);
  const Vec3 corner = rays[0];
  CHECK(corner.isApprox(Vec3(-31.5 / 58.0, -23.5 / 58.0, 1.0).normalized()));
  const Vec3 some = rays[static_cast<std::size_t>(10 * 64 + 40)];
  CHECK(some.isApprox(Vec3((40 - 31.5) / 58.0, (10 - 23.5) / 58.0, 1.0).normalized()));
}

TEST_CASE("with distortion a pixel's ray projects and distorts back onto the pixel", "[sim][property]") {
  Camera c = small_camera();
  c.distortion = OpenCvDistortion{-0.2, 0.05, 0.001, -0.002, 0.0};
  const auto rays = pixel_rays_c(c);
  const Mat3 K = c.camera_matrix();
  const DistortionCoefficients k = distortion_from_opencv(c.distortion, c.fx_px);
  rc::prop("every pixel", [&] {
    const int u = *rc::gen::inRange(0, 64), v = *rc::gen::inRange(0, 48);
    const auto ideal = project_camera_point(K, rays[static_cast<std::size_t>(v * 64 + u)]);
    RC_ASSERT(ideal.has_value());
    const Vec2 observed = distort(k, Vec2(c.cx_px, c.cy_px), *ideal);
    RC_ASSERT((observed - Vec2(u, v)).norm() < 1e-6);
  });
}

TEST_CASE("a level camera over flat ground: sky above the centre row, the shaded ground below", "[sim][analytic]") {
  const Camera c = small_camera();
  Scene scene;
  scene.materials.push_back(Material{"ground", 0.3, 0.5, {}, {}, 0});
  scene.grounds.push_back(GroundPlane{0.0, 0});
  scene.sky = Sky{0.9, 0.5};
  scene.lighting = Lighting{Vec3(0, 0, -1), 0.4};  // sun at the zenith: n·s = 1, so grey = albedo
  Rng rng(1);
  const cv::Mat image = render_image(scene, c, noiseless(), pixel_rays_c(c), level_camera_looking_north(), rng);
  // Row 47 looks (47 − 23.5)/58 below the horizon: the ground, 0.5·(0.4 + 0.6·1)·255 = 127.5 → 128.
  CHECK(image.at<unsigned char>(47, 10) == 128);
  // Row 0 looks 23.5/58 above the horizon: elevation sin = 0.3756…, grey 0.9 + (0.5 − 0.9)·√0.3756.
  const double e = (23.5 / 58.0) / std::sqrt(1.0 + (23.5 / 58.0) * (23.5 / 58.0) + (10 - 31.5) * (10 - 31.5) / (58.0 * 58.0));
  CHECK(image.at<unsigned char>(0, 10) == std::lround(255.0 * (0.9 - 0.4 * std::sqrt(e))));
  CHECK(image.at<unsigned char>(23, 10) > image.at<unsigned char>(24, 10));  // the horizon lies between
}

TEST_CASE("pixel noise has the configured spread and no bias", "[sim][property]") {
  Camera c = small_camera();
  c.width_px = 200;
  c.height_px = 100;
  c.cx_px = 99.5;
  c.cy_px = 49.5;
  CameraSimConfig e;
  e.pixel_noise_grey = 3.0;
  Scene scene;
  scene.sky = Sky{0.5, 0.5};  // a uniform grey of 127.5
  Rng rng(11);
  const cv::Mat image = render_image(scene, c, e, pixel_rays_c(c), level_camera_looking_north(), rng);
  cv::Scalar mean, stddev;
  cv::meanStdDev(image, mean, stddev);
  CHECK(mean[0] == Approx(127.5).margin(0.1));   // 20 000 pixels: σ/√n = 0.02
  CHECK(stddev[0] == Approx(std::sqrt(9.0 + 1.0 / 12)).epsilon(0.03));  // noise and rounding
}

TEST_CASE("the true range image: the distance to the ground along each ray, NaN for the sky, in centimetres on disk", "[sim][analytic]") {
  const Camera c = small_camera();
  Scene scene;
  scene.materials.push_back(Material{"ground", 0.3, 0.5, {}, {}, 0});
  scene.grounds.push_back(GroundPlane{0.0, 0});
  Rng rng(1);
  const Mat4 pose = level_camera_looking_north();
  const RenderedExposure e = render_exposure(scene, c, noiseless(), pixel_rays_c(c), pose, rng);
  // Row 47, column 10 looks down by (47 − 23.5)/58 per unit forward: the ground −z_o below the camera is
  // met at range h·|d|/d_down.
  const double h = -pose(2, 3), right = (10 - 31.5) / 58.0, down = (47 - 23.5) / 58.0;
  CHECK(e.range_m.at<float>(47, 10) == Approx(h * std::sqrt(1 + right * right + down * down) / down).epsilon(1e-6));
  CHECK(std::isnan(e.range_m.at<float>(0, 10)));
  const cv::Mat png = dataset::true_range_png(e.range_m);
  CHECK(png.at<std::uint16_t>(0, 10) == 0);
  CHECK(png.at<std::uint16_t>(47, 10) == std::lround(e.range_m.at<float>(47, 10) * 100.0));
  cv::Mat too_far(1, 1, CV_32FC1, cv::Scalar(700.0));
  CHECK_THROWS_WITH(dataset::true_range_png(too_far), Catch::Contains("range_m"));
  cv::Mat infinite(1, 1, CV_32FC1, cv::Scalar(INFINITY));
  CHECK_THROWS_WITH(dataset::true_range_png(infinite), Catch::Contains("range_m"));
}
