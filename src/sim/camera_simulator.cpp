#include "sim/camera_simulator.hpp"

#include <algorithm>
#include <cmath>

#include "sensors/camera_model.hpp"

namespace fovx::sim {

std::vector<Vec3> pixel_rays_c(const Camera& camera) {
  const Mat3 K = camera.camera_matrix();
  const DistortionCoefficients k = camera.distortion_px();
  const Vec2 principal = camera.principal_point_px();
  std::vector<Vec3> rays;
  rays.reserve(static_cast<std::size_t>(camera.width_px) * static_cast<std::size_t>(camera.height_px));
  for (int v = 0; v < camera.height_px; ++v) {
    for (int u = 0; u < camera.width_px; ++u) {
      const Vec2 observed(u, v);
      rays.push_back(ray_c_from_pixel(K, undistort(k, principal, observed)));
    }
  }
  return rays;
}

cv::Mat render_image(const Scene& scene, const Camera& camera, const CameraSimConfig& config,
                     const std::vector<Vec3>& rays_c, const Mat4& T_o_from_c, Rng& rng) {
  cv::Mat image(camera.height_px, camera.width_px, CV_8UC1);
  const Mat3 R = T_o_from_c.topLeftCorner<3, 3>();
  const Vec3 origin = T_o_from_c.topRightCorner<3, 1>();
  std::size_t index = 0;
  for (int v = 0; v < camera.height_px; ++v) {
    auto* row = image.ptr<unsigned char>(v);
    for (int u = 0; u < camera.width_px; ++u, ++index) {
      const Ray ray{origin, R * rays_c[index]};
      const auto hit = first_hit(scene, ray, config.max_range_m);
      const double grey = hit ? shaded_grey(scene, *hit) : sky_grey(scene.sky, ray.direction_o);
      const double value = 255.0 * grey + config.pixel_noise_grey * rng.standard_normal();
      row[u] = static_cast<unsigned char>(std::clamp(std::lround(value), 0L, 255L));
    }
  }
  return image;
}

}  // namespace fovx::sim
