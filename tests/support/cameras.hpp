#pragma once
// Ideal pinhole cameras for tests: square pixels, the principal point at the image centre.

#include "fovx/sensors/camera.hpp"

namespace fovx::test {

inline Camera pinhole_camera(int width_px, int height_px, double focal_length_px) {
  Camera c;
  c.width_px = width_px;
  c.height_px = height_px;
  c.fx_px = c.fy_px = focal_length_px;
  c.cx_px = (width_px - 1) / 2.0;
  c.cy_px = (height_px - 1) / 2.0;
  return c;
}

}  // namespace fovx::test
