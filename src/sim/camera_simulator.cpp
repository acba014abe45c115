#include "sim/camera_simulator.hpp"

#include <algorithm>
#include <cmath>


namespace fovx::sim {

std::vector<Vec3> pixel_rays_c(const Camera& camera) { return pixel_grid(camera).ray_c; }

RenderedExposure render_exposure(const Scene& scene, const Camera& camera, const CameraSimConfig& config,
                                 const std::vector<Vec3>& rays_c, const Mat4& T_o_from_c, Rng& rng) {
  RenderedExposure exposure{cv::Mat(camera.height_px, camera.width_px, CV_8UC1),
                            cv::Mat(camera.height_px, camera.width_px, CV_32FC1)};
  const Mat3 R = T_o_from_c.topLeftCorner<3, 3>();
  const Vec3 origin = T_o_from_c.topRightCorner<3, 1>();
  std::size_t index = 0;
  for (int v = 0; v < camera.height_px; ++v) {
    auto* row = exposure.image.ptr<unsigned char>(v);
    auto* range = exposure.range_m.ptr<float>(v);
    for (int u = 0; u < camera.width_px; ++u, ++index) {
      const Ray ray{origin, R * rays_c[index]};
      const auto hit = first_hit(scene, ray, config.max_range_m);
      const double grey = hit ? shaded_grey(scene, *hit) : sky_grey(scene.sky, ray.direction_o);
      const double value = 255.0 * grey + config.pixel_noise_grey * rng.standard_normal();
      row[u] = static_cast<unsigned char>(std::clamp(std::lround(value), 0L, 255L));
      range[u] = hit ? static_cast<float>(hit->range_m) : NAN;
    }
  }
  return exposure;
}

cv::Mat render_image(const Scene& scene, const Camera& camera, const CameraSimConfig& config,
                     const std::vector<Vec3>& rays_c, const Mat4& T_o_from_c, Rng& rng) {
  return render_exposure(scene, camera, config, rays_c, T_o_from_c, rng).image;
}

}  // namespace fovx::sim
