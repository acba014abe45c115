#include "fovx/fusion/laser_buffer.hpp"

#include <string>

#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"

namespace fovx {

std::vector<const ScanRays*> buffered_scans_at(const std::vector<ScanRays>& scans, double t_c_s, const LaserBufferParameters& parameters) {
  if (parameters.scans < 1) throw InvalidArgument("parameters.scans", "must be at least 1");
  require_finite(t_c_s, "t_c_s");
  std::size_t complete = 0;
  for (std::size_t k = 0; k < scans.size(); ++k) {
    const std::string name = "scans[" + std::to_string(k) + "].t_end_s";
    require_finite(scans[k].t_end_s, name);
    if (k > 0 && scans[k].t_end_s < scans[k - 1].t_end_s) {
      throw InvalidArgument(name,
                            "must not be earlier than scan " + std::to_string(k - 1) + "'s: the scans must be in the order of t_end_s");
    }
    if (scans[k].t_end_s <= t_c_s) complete = k + 1;
  }
  const std::size_t kept = std::min(complete, static_cast<std::size_t>(parameters.scans));
  std::vector<const ScanRays*> buffer;
  for (std::size_t k = complete - kept; k < complete; ++k) buffer.push_back(&scans[k]);
  return buffer;
}

Transform<frame::c, frame::o> transform_c_from_o_at(const NavigationHistory& navigation, const Transform<frame::b, frame::c>& T_b_from_c,
                                                    double t_c_s) {
  return (navigation.transform_o_from_b_at(t_c_s, NavigationChoice::valid_at, "t_c_s") * T_b_from_c).inverse();
}

ProjectedBuffer projected_buffer(const std::vector<const ScanRays*>& scans, const Transform<frame::c, frame::o>& T_c_from_o,
                                 const Camera& edge_camera) {
  ProjectedBuffer out;
  for (const ScanRays* scan : scans) {
    const bool is_tail = scan == scans.back();
    for (const LaserRay& ray : scan->rays) {
      const ImageProjection p = project_into_image(edge_camera, T_c_from_o, ray.end_o);
      if (p.status == ProjectionStatus::behind_camera) {
        ++out.behind_camera;
      } else if (p.status == ProjectionStatus::outside_image) {
        ++out.outside_image;
      } else {
        const ProjectedBeam beam{ray.end_o, p.p_c, p.q_px, ray.range_m, scan->scan, ray.beam};
        out.buffer.push_back(beam);
        if (is_tail) out.tail.push_back(beam);
      }
    }
  }
  return out;
}

}  // namespace fovx
