#pragma once
// spec: ALG-laser-buffer, EQ-4.2 (spec/4.3-preprocessing.md) — §4.3.2: the last n_buf complete scans,
// each beam in o at its own time (EQ-4.1, pipeline/dataset_rays.hpp), and at an exposure the whole buffer in
// c at the exposure time, projected into the edge image.

#include <vector>

#include "fovx/geometry/navigation_history.hpp"
#include "fovx/map/scan_rays.hpp"
#include "fovx/sensors/camera.hpp"

namespace fovx {

struct LaserBufferParameters {
  int scans = 9;  ///< n_buf ≥ 1: the latest scan and eight older ones (Fig. 4.30a)
};

/// The FIFO's content at an exposure t_c_s: the last n_buf scans that were complete by then
/// (t_end_s ≤ t_c_s), oldest first, so back() is the tail A_t; empty when no scan was complete. scans
/// must be ordered by t_end_s (else an InvalidArgument naming the first scan out of order,
/// scans[k].t_end_s); n_buf < 1 names parameters.scans.
/// spec: ALG-laser-buffer
std::vector<const ScanRays*> buffered_scans_at(const std::vector<ScanRays>& scans, double t_c_s, const LaserBufferParameters& parameters);

/// T_c_from_o(t_c) = (T_o_from_b(t_c)·T_b_from_c)⁻¹ with the solution ALG-sensor-pose-at-time chooses for
/// t_c (ERR-4.3 for the direction); an InvalidArgument naming t_c_s when there is none.
/// spec: EQ-4.2
Transform<frame::c, frame::o> transform_c_from_o_at(const NavigationHistory& navigation, const Transform<frame::b, frame::c>& T_b_from_c,
                                                    double t_c_s);

/// A buffered beam as the camera saw it at t_c.
struct ProjectedBeam {
  Vec3 p_o = Vec3::Zero();
  Vec3 p_c = Vec3::Zero();
  Vec2 q_px = Vec2::Zero();  ///< continuous edge-image pixel (distorted)
  double range_m = 0.0;
  int scan = 0;  ///< dataset index of its scan
  int beam = 0;
};

struct ProjectedBuffer {
  std::vector<ProjectedBeam> tail;    ///< the in_image beams of the tail scan, in beam order
  std::vector<ProjectedBeam> buffer;  ///< the in_image beams of all buffered scans (tail included)
  int behind_camera = 0;              ///< beams dropped, by status
  int outside_image = 0;
};

/// Every beam of the buffer into c (EQ-4.2) and into the edge image (ALG-image-projection); beams that are
/// not in_image are dropped and counted.
/// spec: EQ-4.2
ProjectedBuffer projected_buffer(const std::vector<const ScanRays*>& scans, const Transform<frame::c, frame::o>& T_c_from_o,
                                 const Camera& edge_camera);

}  // namespace fovx
