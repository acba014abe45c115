#include "fovx/sim/camera_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace fovx::sim {

std::vector<Vec3> pixel_rays_c(const Camera& camera) { return pixel_grid(camera).ray_c; }

namespace {

// What one pixel sees of the surface it hits: the angle of a pixel at the image's centre, 1/f, at the
// range, stretched along the direction the surface tilts away (grazing is bounded at 1/20).
PixelFootprint pixel_footprint(const Camera& camera, const SurfaceHit& hit, const Vec3& direction_o) {
  const double across_m = hit.range_m / camera.fx_px;
  return PixelFootprint{across_m, across_m / std::max(std::abs(hit.normal_o.dot(direction_o)), 0.05)};
}

}  // namespace

double natural_vignetting_factor(const Vec3& ray_c) {
  const double cos_angle = ray_c.z() / ray_c.norm();
  return (cos_angle * cos_angle) * (cos_angle * cos_angle);
}

RenderedExposure render_exposure(const Scene& scene, const Camera& camera, const CameraSimParameters& config,
                                 const std::vector<Vec3>& rays_c, const Mat4& T_o_from_c, Rng& rng) {
  RenderedExposure exposure{cv::Mat(camera.height_px, camera.width_px, CV_8UC1), cv::Mat(camera.height_px, camera.width_px, CV_32FC1)};
  cv::Mat grey(camera.height_px, camera.width_px, CV_64FC1);
  const Mat3 R = T_o_from_c.topLeftCorner<3, 3>();
  const Vec3 origin = T_o_from_c.topRightCorner<3, 1>();
  std::size_t index = 0;
  for (int v = 0; v < camera.height_px; ++v) {
    auto* row = grey.ptr<double>(v);
    auto* range = exposure.range_m.ptr<float>(v);
    for (int u = 0; u < camera.width_px; ++u, ++index) {
      const Ray ray{origin, R * rays_c[index]};
      const auto hit = first_hit(scene, ray, config.max_range_m);
      const PixelFootprint footprint =
          hit && config.integrate_pixel_footprint ? pixel_footprint(camera, *hit, ray.direction_o) : PixelFootprint{};
      const double radiance_grey = hit ? shaded_grey(scene, *hit, footprint) : sky_grey(scene.sky, ray.direction_o);
      row[u] = config.natural_vignetting ? radiance_grey * natural_vignetting_factor(rays_c[index]) : radiance_grey;
      range[u] = hit ? static_cast<float>(hit->range_m) : NAN;
    }
  }
  if (config.blur_sigma_px > 0.0)
    cv::GaussianBlur(grey, grey, cv::Size(), config.blur_sigma_px, config.blur_sigma_px, cv::BORDER_REPLICATE);
  for (int v = 0; v < camera.height_px; ++v) {
    const auto* in = grey.ptr<double>(v);
    auto* out = exposure.image.ptr<unsigned char>(v);
    for (int u = 0; u < camera.width_px; ++u) {
      const double value = 255.0 * in[u] + config.pixel_noise_grey * rng.standard_normal();
      out[u] = static_cast<unsigned char>(std::clamp(std::lround(value), 0L, 255L));
    }
  }
  return exposure;
}

cv::Mat render_image(const Scene& scene, const Camera& camera, const CameraSimParameters& config, const std::vector<Vec3>& rays_c,
                     const Mat4& T_o_from_c, Rng& rng) {
  return render_exposure(scene, camera, config, rays_c, T_o_from_c, rng).image;
}

}  // namespace fovx::sim
