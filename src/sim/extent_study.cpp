#include "fovx/sim/extent_study.hpp"

#include <cmath>
#include <optional>

#include "fovx/geometry/pose_extrapolation.hpp"
#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/sensors/scan_geometry.hpp"

namespace fovx::sim {
namespace {

constexpr double kMaxOffPlane_m = 0.3;

struct PlateInLaser {
  Vec3 centre_l, normal_l;
};

class ScanView {
public:
  ScanView(const Scenario& s, const SimulatedScan& scan) : s_(s), scan_(scan) {}
  double angle_of(int i) const { return s_.laser.first_beam_angle_rad + i * s_.laser.angular_step_rad; }
  double range(int i) const { return scan_.readings[static_cast<std::size_t>(i)].range_m; }
  double intensity(int i) const { return scan_.readings[static_cast<std::size_t>(i)].intensity; }
  Vec3 point(int i) const { return point_l_line_scanner(range(i), angle_of(i)); }
  int beams() const { return s_.laser.beam_count; }
  bool on_plate(int i, const PlateInLaser& p) const {
    return std::isfinite(range(i)) && std::abs(p.normal_l.dot(point(i) - p.centre_l)) < kMaxOffPlane_m;
  }

private:
  const Scenario& s_;
  const SimulatedScan& scan_;
};

std::optional<ExtentMeasurement> measured(const ScanView& v, const PlateInLaser& p) {
  const double bearing = std::atan2(p.centre_l.x(), p.centre_l.z());
  int centre = 0;
  for (int i = 0; i < v.beams(); ++i) {
    if (std::abs(v.angle_of(i) - bearing) < std::abs(v.angle_of(centre) - bearing)) centre = i;
  }
  if (!v.on_plate(centre, p)) return std::nullopt;
  int first = centre, last = centre;
  while (first > 0 && v.on_plate(first - 1, p)) --first;
  while (last + 1 < v.beams() && v.on_plate(last + 1, p)) ++last;
  const int third = (last - first + 1) / 3;
  double mean = 0.0;
  for (int i = first + third; i <= last - third; ++i) mean += v.intensity(i);
  mean /= (last - third) - (first + third) + 1;
  int r0 = first, r1 = last;
  while (v.intensity(r0) < 0.5 * mean) ++r0;
  while (v.intensity(r1) < 0.5 * mean) --r1;
  ExtentMeasurement m;
  m.distance_m = std::abs(p.normal_l.dot(p.centre_l));
  m.by_range_m = (v.point(last) - v.point(first)).norm();
  m.by_intensity_m = (v.point(r1) - v.point(r0)).norm();
  return m;
}

}  // namespace

std::vector<ExtentMeasurement> extent_measurements(const Scenario& prepared, const std::vector<SimulatedScan>& scans) {
  std::vector<ExtentMeasurement> out;
  for (const SimulatedScan& scan : scans) {
    const Mat4 T_l_from_o = inverse_transform(transform_o_from_b(scan.beam_poses_b.front()) * prepared.truth.T_b_from_l());
    const ScanView view(prepared, scan);
    for (const Patch& patch : prepared.scene.patches) {
      const PlateInLaser plate{transform_point(T_l_from_o, patch.center_o_m),
                               T_l_from_o.topLeftCorner<3, 3>() * patch.half_u_o_m.cross(patch.half_v_o_m).normalized()};
      auto m = measured(view, plate);
      if (!m) continue;
      m->material = prepared.scene.materials[static_cast<std::size_t>(patch.material)].name;
      m->true_width_m = 2.0 * patch.half_u_o_m.norm();
      out.push_back(*m);
    }
  }
  return out;
}

}  // namespace fovx::sim
