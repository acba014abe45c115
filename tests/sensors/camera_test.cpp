// spec: ALG-pyramid-camera, ALG-image-projection
// The one camera model: its pyramid levels (checked against OpenCV's own downsampling) and the
// projection of world points into its image (checked against cv::projectPoints).
#include <rapidcheck/catch.h>
#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

#include "fovx/sensors/camera.hpp"
#include "support/geometry_generators.hpp"
#include "support/rejection.hpp"

using namespace fovx;
using fovx::test::max_abs_difference;

namespace {

Camera vga() { return Camera{640, 480, 580.0, 580.0, 0.0, 319.5, 239.5, {}}; }

// A Gaussian blob of σ = 3 px at (x, y), and the intensity centroid of an image.
cv::Mat blob(int width, int height, double x, double y) {
  cv::Mat image(height, width, CV_32F);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u)
      image.at<float>(v, u) = static_cast<float>(200.0 * std::exp(-((u - x) * (u - x) + (v - y) * (v - y)) / 18.0));
  }
  return image;
}

Vec2 centroid(const cv::Mat& image) {
  const cv::Moments m = cv::moments(image);
  return Vec2(m.m10 / m.m00, m.m01 / m.m00);
}

}  // namespace

TEST_CASE("pyramid cameras of a VGA camera, by hand", "[ALG-pyramid-camera][analytic]") {
  const Camera half = camera_at_pyramid_level(vga(), 1);
  CHECK(half.width_px == 320);
  CHECK(half.height_px == 240);
  CHECK(half.fx_px == 290.0);
  CHECK(half.cx_px == 159.75);
  CHECK(half.cy_px == 119.75);
  const Camera mean = camera_at_pyramid_level(vga(), 1, PyramidDownsampling::mean_of_four);
  CHECK(mean.cx_px == 159.5);  // (319.5 − 0.5)/2: the block of pixels 318, 319 sits on 318.5
  CHECK(mean.cy_px == 119.5);
  const Camera quarter = camera_at_pyramid_level(vga(), 2);
  CHECK(quarter.fy_px == 145.0);
  CHECK(quarter.cx_px == 79.875);
  Camera odd = vga();
  odd.width_px = 641;
  CHECK(camera_at_pyramid_level(odd, 1).width_px == 321);  // cv::pyrDown keeps ⌈w/2⌉
  CHECK(camera_at_pyramid_level(odd, 1, PyramidDownsampling::mean_of_four).width_px == 320);
  CHECK(max_abs_difference(full_resolution_pixel(Vec2(10, 20), 1), Vec2(20, 40)) == 0.0);
  CHECK(max_abs_difference(full_resolution_pixel(Vec2(10, 20), 1, PyramidDownsampling::mean_of_four), Vec2(20.5, 40.5)) == 0.0);
  CHECK(max_abs_difference(full_resolution_pixel(Vec2(10, 20), 2, PyramidDownsampling::mean_of_four), Vec2(41.5, 81.5)) == 0.0);
  CHECK(fovx::test::rejected_argument([] { camera_at_pyramid_level(vga(), -1); }) == "level");
  Camera bad = vga();
  bad.fy_px = 0;
  CHECK(fovx::test::rejected_argument([&] { camera_at_pyramid_level(bad, 1); }) == "camera.fy_px");
  // Each distortion coefficient by its own name, not one name for all five.
  bad = vga();
  bad.distortion.p2 = NAN;
  CHECK(fovx::test::rejected_argument([&] { camera_at_pyramid_level(bad, 1); }) == "camera.distortion.p2");
  bad = vga();
  bad.distortion.k3 = -INFINITY;
  CHECK(fovx::test::rejected_argument([&] { camera_at_pyramid_level(bad, 1); }) == "camera.distortion.k3");
}

TEST_CASE("a pyramid level's pixel sits where OpenCV's downsampling puts it", "[ALG-pyramid-camera][property]") {
  rc::prop("a blob found again on the level", [] {
    const double x = *fovx::test::uniform(20, 76), y = *fovx::test::uniform(20, 60);
    const cv::Mat full = blob(96, 80, x, y);
    cv::Mat gaussian, mean;
    cv::pyrDown(full, gaussian);
    cv::resize(full, mean, cv::Size(48, 40), 0, 0, cv::INTER_AREA);
    RC_ASSERT(max_abs_difference(full_resolution_pixel(centroid(gaussian), 1), Vec2(x, y)) < 0.02);
    RC_ASSERT(max_abs_difference(full_resolution_pixel(centroid(mean), 1, PyramidDownsampling::mean_of_four), Vec2(x, y)) < 0.02);
  });
  rc::prop("projecting with the level's camera is projecting and mapping the pixel", [] {
    Camera c = vga();
    c.distortion = OpenCvDistortion{*fovx::test::uniform(-0.2, 0.1), *fovx::test::uniform(-0.05, 0.05), 0.0, 0.0, 0.0};
    const auto downsampling = *rc::gen::element(PyramidDownsampling::gaussian, PyramidDownsampling::mean_of_four);
    const int level = *rc::gen::inRange(1, 4);
    const Vec3 p(*fovx::test::uniform(-4, 4), *fovx::test::uniform(-3, 3), *fovx::test::uniform(5, 20));
    const Transform<frame::c, frame::o> identity;
    const ImageProjection on_level = project_into_image(camera_at_pyramid_level(c, level, downsampling), identity, p);
    const ImageProjection on_full = project_into_image(c, identity, p);
    RC_ASSERT(max_abs_difference(full_resolution_pixel(on_level.q_px, level, downsampling), on_full.q_px) < 1e-9);
  });
}

TEST_CASE("projections into a VGA image, by hand", "[ALG-image-projection][analytic]") {
  const Transform<frame::c, frame::o> identity;
  const ImageProjection ahead = project_into_image(vga(), identity, Vec3(1, 0.5, 10));
  CHECK(ahead.status == ProjectionStatus::in_image);
  CHECK(max_abs_difference(ahead.q_px, Vec2(319.5 + 58.0, 239.5 + 29.0)) < 1e-12);
  CHECK(max_abs_difference(ahead.q_ideal_px, ahead.q_px) == 0.0);
  CHECK(project_into_image(vga(), identity, Vec3(0, 0, -1)).status == ProjectionStatus::behind_camera);
  CHECK(project_into_image(vga(), identity, Vec3(0, 0, 0)).status == ProjectionStatus::behind_camera);
  CHECK(project_into_image(vga(), identity, Vec3(10, 0, 10)).status == ProjectionStatus::outside_image);
  // The image covers the pixel areas [−½, w − ½): the left border is in, the right border out.
  CHECK(project_into_image(vga(), identity, Vec3(-320.0 / 580.0, 0, 1)).status == ProjectionStatus::in_image);
  CHECK(project_into_image(vga(), identity, Vec3(320.0 / 580.0, 0, 1)).status == ProjectionStatus::outside_image);
  // A camera 2 m north of o looking north (c's z = north): a point 12 m north is 10 m ahead.
  Mat3 R_o_from_c;
  R_o_from_c << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  const auto T_c_from_o = Transform<frame::o, frame::c>::from_rotation_translation(R_o_from_c, Vec3(2, 0, 0), "T_o_from_c").inverse();
  const ImageProjection north = project_into_image(vga(), T_c_from_o, Vec3(12, 1, 0.5));
  CHECK(max_abs_difference(north.p_c, Vec3(1, 0.5, 10)) < 1e-12);
  // The point is named after its frame, as the caller knows it.
  CHECK(fovx::test::rejected_argument([&] { project_into_image(vga(), identity, Vec3(NAN, 0, 1)); }) == "p_o");
  const Transform<frame::c, frame::l> laser_at_camera;
  CHECK(fovx::test::rejected_argument([&] { project_into_image(vga(), laser_at_camera, Vec3(0, INFINITY, 1)); }) == "p_l");
}

TEST_CASE("the projection agrees with cv::projectPoints", "[ALG-image-projection][property]") {
  rc::prop("random poses, points and lenses", [] {
    Camera c = vga();
    c.distortion = OpenCvDistortion{*fovx::test::uniform(-0.3, 0.1), *fovx::test::uniform(-0.05, 0.05), *fovx::test::uniform(-0.002, 0.002),
                                    *fovx::test::uniform(-0.002, 0.002), 0.0};
    const Mat4 T = *fovx::test::any_rigid_transform();
    const auto T_c_from_o = Transform<frame::c, frame::o>::from_matrix(T, "T_c_from_o");
    const Vec3 p_c(*fovx::test::uniform(-0.6, 0.6), *fovx::test::uniform(-0.45, 0.45), 1.0);
    const Vec3 p_o = T_c_from_o.inverse() * (*fovx::test::uniform(1, 50) * p_c);
    const ImageProjection ours = project_into_image(c, T_c_from_o, p_o);
    RC_ASSERT(ours.status != ProjectionStatus::behind_camera);
    cv::Mat R, rvec, K, dist;
    cv::eigen2cv(Mat3(T.topLeftCorner<3, 3>()), R);
    cv::Rodrigues(R, rvec);
    const cv::Vec3d tvec(T(0, 3), T(1, 3), T(2, 3));
    cv::eigen2cv(c.camera_matrix(), K);
    dist = (cv::Mat_<double>(1, 5) << c.distortion.k1, c.distortion.k2, c.distortion.p1, c.distortion.p2, c.distortion.k3);
    std::vector<cv::Point2d> q;
    cv::projectPoints(std::vector<cv::Point3d>{{p_o.x(), p_o.y(), p_o.z()}}, rvec, tvec, K, dist, q);
    RC_ASSERT(std::abs(ours.q_px.x() - q[0].x) < 1e-8);
    RC_ASSERT(std::abs(ours.q_px.y() - q[0].y) < 1e-8);
    const bool inside = q[0].x >= -0.5 && q[0].x < 639.5 && q[0].y >= -0.5 && q[0].y < 479.5;
    RC_ASSERT((ours.status == ProjectionStatus::in_image) == inside);
  });
}

TEST_CASE("a camera whose halved focal length underflows has no pyramid level, and its far pixels are named by the camera",
          "[ALG-pyramid-camera][ALG-image-projection][ALG-undistort][bad-input]") {
  Camera tiny = vga();
  tiny.fx_px = 5e-324;
  CHECK(fovx::test::rejected_argument([&] { camera_at_pyramid_level(tiny, 1); }) == "fx_px, fy_px");
  CHECK(fovx::test::rejected_argument([&] { camera_at_pyramid_level(tiny, 0); }) == "(nothing rejected)");
  // The distortion of an ideal pixel 10³⁰⁸ px away overflows: named as the projection's q_px, with the
  // camera's parameters and p_c it comes from (before, distort's own distortion_px).
  Camera distorted = vga();
  distorted.distortion = OpenCvDistortion{-0.08, 0.02, 0.0, 0.0, 0.0};
  distorted.fy_px = 1e308;
  CHECK_THAT(fovx::test::rejection_message([&] { project_camera_frame_point(distorted, Vec3(0.1, 0.2, 1.0)); }),
             Catch::StartsWith("argument 'q_px'") && Catch::Contains("fy_px") && Catch::Contains("p_c"));
  // An undistortion that does not converge names the camera's parameters beside its coefficients.
  Camera strong = vga();
  strong.distortion = OpenCvDistortion{1e308, 0.0, 0.0, 0.0, 0.0};
  CHECK_THAT(fovx::test::rejection_message([&] { ideal_pixel(strong, Vec2(600, 400)); }),
             Catch::StartsWith("argument 'q_observed_px'") && Catch::Contains("k1"));
}
