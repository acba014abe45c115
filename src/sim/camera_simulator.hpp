#pragma once
// The camera simulator (docs/simulator.md): one ray per pixel through the lens model of §2.3.2 into the
// scene, diffuse shading from the sun, textures averaged over the pixel's footprint, sky where nothing is
// hit, the lens's natural vignetting and blur, Gaussian pixel noise, 8-bit grey.

#include <opencv2/core.hpp>
#include <vector>

#include "fovx/core/random.hpp"
#include "fovx/sensors/camera.hpp"
#include "fovx/sim/scene.hpp"

namespace fovx::sim {

/// What the simulator adds to the camera model: when it exposes, how noisy, how far it sees.
struct CameraSimParameters {
  double frame_rate_hz = 30.0;
  double first_exposure_s = 0.0;  ///< exposures at first + k / rate, asynchronous to the scans
  double pixel_noise_grey = 2.0;  ///< σ of the Gaussian pixel noise, in grey levels (0…255)
  double max_range_m = 500.0;     ///< farther surfaces are drawn as sky
  /// Each pixel sees its textures averaged over its footprint on the surface (range/f across, stretched
  /// by 1/|cos| of the incidence), not sampled at its centre; off: point samples (earlier versions).
  bool integrate_pixel_footprint = false;
  double blur_sigma_px = 0.0;  ///< the lens's blur, a Gaussian of this σ before the noise; 0: none
  /// The lens's natural vignetting: the irradiance falls as cos⁴ of the angle between a pixel's ray and
  /// the optical axis (the cos⁴ law); off: every pixel as bright as the centre (earlier versions).
  bool natural_vignetting = false;
};

/// The cos⁴ law's factor for a ray in c (its angle to the optical axis z_c): 1 on the axis.
double natural_vignetting_factor(const Vec3& ray_c);

/// The unit direction in c of every pixel's centre, row-major; with distortion the observed pixel is
/// undistorted first (ALG-undistort), so the image shows the distortion.
std::vector<Vec3> pixel_rays_c(const Camera& camera);

/// One exposure and its truth: the image and the range along each pixel's ray to the first surface.
struct RenderedExposure {
  cv::Mat image;    ///< CV_8UC1, height × width
  cv::Mat range_m;  ///< CV_32FC1, NaN where the ray meets nothing within max_range_m (sky)
};
RenderedExposure render_exposure(const Scene& scene, const Camera& camera, const CameraSimParameters& config,
                                 const std::vector<Vec3>& rays_c, const Mat4& T_o_from_c, Rng& rng);

/// One exposure from the camera pose T_o_from_c: CV_8UC1, height × width.
cv::Mat render_image(const Scene& scene, const Camera& camera, const CameraSimParameters& config, const std::vector<Vec3>& rays_c,
                     const Mat4& T_o_from_c, Rng& rng);

}  // namespace fovx::sim
