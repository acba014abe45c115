// The camera simulator: pixel rays through the lens model, and a rendered ground and sky by hand.
#include <rapidcheck.h>
#include <rapidcheck/catch.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "fovx/dataset/true_range_image.hpp"
#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/sensors/camera_model.hpp"
#include "fovx/sim/camera_simulator.hpp"
#include "support/cameras.hpp"
#include "support/geometry_generators.hpp"

namespace {

using namespace fovx;
using namespace fovx::sim;

Camera small_camera() { return test::pinhole_camera(64, 48, 58.0); }

CameraSimParameters noiseless() {
  CameraSimParameters e;
  e.pixel_noise_grey = 0.0;
  return e;
}

// The camera looks north and level from 2 m above the ground: c's z = north, x = east, y = down.
Mat4 level_camera_looking_north() {
  Mat3 R_o_from_c;
  R_o_from_c << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  return homogeneous_transform(R_o_from_c, Vec3(0, 0, -2));
}

// A flat ground of albedo 0.5 under the sky, the sun at the zenith: n·s = 1, so its grey is the albedo.
Scene lit_ground_under(const Sky& sky) {
  Scene scene;
  scene.materials.push_back(Material{"ground", 0.3, 0.5, {}, {}, 0});
  scene.grounds.push_back(GroundPlane{0.0, 0, {}});
  scene.sky = sky;
  scene.lighting = Lighting{Vec3(0, 0, -1), 0.4};
  return scene;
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
  const Scene scene = lit_ground_under(Sky{0.9, 0.5});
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
  CameraSimParameters e;
  e.pixel_noise_grey = 3.0;
  Scene scene;
  scene.sky = Sky{0.5, 0.5};  // a uniform grey of 127.5
  Rng rng(11);
  const cv::Mat image = render_image(scene, c, e, pixel_rays_c(c), level_camera_looking_north(), rng);
  cv::Scalar mean, stddev;
  cv::meanStdDev(image, mean, stddev);
  CHECK(mean[0] == Approx(127.5).margin(0.1));                          // 20 000 pixels: σ/√n = 0.02
  CHECK(stddev[0] == Approx(std::sqrt(9.0 + 1.0 / 12)).epsilon(0.03));  // noise and rounding
}

TEST_CASE("the true range image: the distance to the ground along each ray, NaN for the sky, in centimetres on disk", "[sim][analytic]") {
  const Camera c = small_camera();
  Scene scene;
  scene.materials.push_back(Material{"ground", 0.3, 0.5, {}, {}, 0});
  scene.grounds.push_back(GroundPlane{0.0, 0, {}});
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

TEST_CASE("a photograph's spread over blocks of 1 to 32 texels is the one numpy measures", "[sim][analytic]") {
  // grass.png (fixtures/textures): numpy's standard deviation of the 2^k × 2^k block means over their mean
  // (im.reshape(n, b, n, b).mean(axis=(1, 3)).std() / im.mean() for b = 2^k, n = 512/b).
  const PhotoTexture photo(FOVX_SOURCE_DIR "/fixtures/textures/grass.png", 0.4);
  const double texel = 0.4 / 512.0;
  CHECK(photo.texel_m() == texel);
  const std::vector<double> numpy{0.32637714781003335, 0.2841631055928257,  0.2299374265339428,
                                  0.17014120792722667, 0.11063208382476883, 0.06542448494521089};
  for (std::size_t k = 0; k < numpy.size(); ++k) {
    CHECK(photo.relative_sd(std::ldexp(texel, static_cast<int>(k))) == Approx(numpy[k]).epsilon(1e-9));
  }
  CHECK(photo.relative_sd(0.0) == Approx(numpy[0]).epsilon(1e-9));  // below a texel: the texels' own
  // Beyond 32 texels the line through the last two levels: one octave further, 0.0654²/0.1106.
  CHECK(photo.relative_sd(64.0 * texel) == Approx(numpy[5] * numpy[5] / numpy[4]).epsilon(1e-9));
  CHECK_THROWS_WITH(PhotoTexture(FOVX_TEST_DATA_DIR "/step_and_disc_64x48.png", 1.0), Catch::Contains("power of two"));
  // Too small for two levels of 16 blocks (an 8 px photograph once read past its measured levels).
  const std::filesystem::path small = std::filesystem::temp_directory_path() / "fovx_photo_8px.png";
  cv::Mat eight(8, 8, CV_8UC1);
  cv::randu(eight, 0, 255);
  cv::imwrite(small.string(), eight);
  CHECK_THROWS_WITH(PhotoTexture(small, 0.1), Catch::Contains("at least 32 px"));
  std::filesystem::remove(small);
}

TEST_CASE("a pixel's footprint averages the texture: the noise's contrast falls, the photo's spread follows its area", "[sim][analytic]") {
  Texture noise{Texture::Pattern::noise, 0.05, 0.2, nullptr};
  const Vec2 at(1.234, 5.678);
  const double point = texture_factor(noise, 3, at) - 1.0;
  // Four lattice cells along the footprint: a quarter of the deviation; within one cell: all of it.
  CHECK(texture_factor(noise, 3, at, PixelFootprint{0.01, 0.2}) - 1.0 == Approx(0.25 * point).epsilon(1e-12));
  CHECK(texture_factor(noise, 3, at, PixelFootprint{0.01, 0.04}) - 1.0 == Approx(point).epsilon(1e-12));
  // A photo's deviations over many pixels have its spread at the footprint's area (here 2 × 8 mm = 4 mm²).
  Texture photo{Texture::Pattern::photo, 0.4, 1.0,
                std::make_shared<const PhotoTexture>(FOVX_SOURCE_DIR "/fixtures/textures/grass.png", 0.4)};
  const PixelFootprint footprint{0.002, 0.008};
  double sum = 0.0, squares = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double d = texture_factor(photo, 11, Vec2(0.002 * k, 0.3), footprint) - 1.0;
    sum += d;
    squares += d * d;
  }
  const double expected = photo.photo->relative_sd(0.004);
  CHECK(std::abs(sum / n) < 4.0 * expected / std::sqrt(n));
  CHECK(std::sqrt(squares / n) == Approx(expected).epsilon(0.05));
}

TEST_CASE("the lens blur spreads an edge and keeps the mean grey", "[sim][analytic]") {
  const Camera c = small_camera();
  const Scene scene = lit_ground_under(Sky{0.9, 0.9});
  CameraSimParameters sharp = noiseless(), blurred = noiseless();
  blurred.blur_sigma_px = 1.0;
  Rng a(1), b(1);
  const cv::Mat s = render_image(scene, c, sharp, pixel_rays_c(c), level_camera_looking_north(), a);
  const cv::Mat d = render_image(scene, c, blurred, pixel_rays_c(c), level_camera_looking_north(), b);
  // Far from the horizon (rows 23/24) nothing changes; next to it the step is spread over both sides.
  CHECK(d.at<unsigned char>(5, 10) == s.at<unsigned char>(5, 10));
  CHECK(d.at<unsigned char>(45, 10) == s.at<unsigned char>(45, 10));
  CHECK(d.at<unsigned char>(23, 10) < s.at<unsigned char>(23, 10));
  CHECK(d.at<unsigned char>(24, 10) > s.at<unsigned char>(24, 10));
  CHECK(std::abs(cv::mean(d)[0] - cv::mean(s)[0]) < 0.5);
}

TEST_CASE("natural vignetting: a uniform sky falls off as cos⁴ of the angle to the optical axis", "[sim][analytic]") {
  const Camera c = small_camera();  // 64 × 48 px, f = 58 px, centre (31.5, 23.5)
  Scene scene;
  scene.sky = Sky{0.8, 0.8};  // a uniform grey of 204
  CameraSimParameters vignetted = noiseless();
  vignetted.natural_vignetting = true;
  Rng rng(1);
  const cv::Mat image = render_image(scene, c, vignetted, pixel_rays_c(c), level_camera_looking_north(), rng);
  // Pixel (u, v) sees the ray (u − 31.5, v − 23.5, 58): cos α = 58 / |ray|, by hand for two pixels.
  const auto expected = [](double du, double dv) {
    const double cos2 = 58.0 * 58.0 / (du * du + dv * dv + 58.0 * 58.0);
    return std::lround(204.0 * cos2 * cos2);
  };
  CHECK(image.at<unsigned char>(23, 31) == expected(-0.5, -0.5));  // 203.99 → 204
  CHECK(image.at<unsigned char>(0, 0) == expected(-31.5, -23.5));  // cos⁴ = 0.4697 → 95.82
  CHECK(image.at<unsigned char>(0, 0) == 96);
  CameraSimParameters plain = noiseless();
  Rng rng_plain(1);
  CHECK(render_image(scene, c, plain, pixel_rays_c(c), level_camera_looking_north(), rng_plain).at<unsigned char>(0, 0) == 204);
}

TEST_CASE("the cos⁴ factor depends on the ray's direction only and falls with its angle", "[sim][property]") {
  rc::prop("scale and angle", [] {
    const double x = *rc::gen::inRange(-1000, 1000) / 100.0, y = *rc::gen::inRange(-1000, 1000) / 100.0;
    const double z = *rc::gen::inRange(1, 1000) / 100.0, scale = *rc::gen::inRange(1, 1000) / 10.0;
    const Vec3 ray(x, y, z);
    RC_ASSERT(std::abs(natural_vignetting_factor(ray * scale) - natural_vignetting_factor(ray)) < 1e-12);
    // Moving the ray further from the axis (x grows away from 0) never brightens it.
    const Vec3 wider(x + (x >= 0 ? 0.5 : -0.5), y, z);
    RC_ASSERT(natural_vignetting_factor(wider) <= natural_vignetting_factor(ray));
    RC_ASSERT(natural_vignetting_factor(Vec3(0, 0, z)) == 1.0);
  });
}
