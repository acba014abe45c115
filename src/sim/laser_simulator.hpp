#pragma once
// The line-scanner simulator (docs/simulator.md): every beam is cast at its own time and pose, its
// footprint (far-field divergence, EQ-2.15) is sampled with sub-rays, the sub-ray returns (EQ-2.18,
// weighted by the Gaussian beam profile) are grouped into echoes by range, and the first echo above
// the detection threshold is the measurement. Noise and outliers come from the forward beam model.

#include <functional>
#include <optional>
#include <vector>

#include "fovx/core/random.hpp"
#include "fovx/geometry/pose_extrapolation.hpp"
#include "fovx/sensors/beam_model.hpp"
#include "fovx/sim/scene.hpp"

namespace fovx::sim {

struct LaserSimulatorParameters {
  int beam_count = 1081;
  double first_beam_angle_rad = -2.356194490192345;  ///< φ of beam 0, from z towards +x
  double angular_step_rad = 0.004363323129985824;
  double beam_time_increment_s = 1.736111111111111e-5;
  double scan_rate_hz = 40.0;
  double min_range_m = 0.1;
  double max_range_m = 30.0;
  double divergence_full_angle_rad = 0.0044;  ///< γ of EQ-2.15 (the footprint's 1/e² diameter)
  int footprint_rings = 3;                    ///< sub-ray rings; 0 = a single central ray
  double footprint_extent = 1.5;              ///< outermost ring in units of the 1/e² radius
  double intensity_scale = 18000.0;           ///< k of EQ-2.18, intensity units · m²
  double detection_threshold = 1.0;           ///< an echo weaker than this is not registered
  double echo_separation_m = 0.5;             ///< returns closer than this in range form one echo
  double intensity_noise_relative = 0.02;     ///< multiplicative Gaussian noise on the intensity
  BeamModel beam_model;                       ///< range noise and outliers; z_max = max_range_m
  /// Echoes farther than far_noise_beyond_m are read with this σ_hit instead (the data sheet's accuracy
  /// falls with the range); none: beam_model's σ_hit at every range (earlier versions).
  std::optional<double> far_sigma_hit_m;
  double far_noise_beyond_m = 10.0;
};

/// One sub-ray of the footprint: offset in units of the 1/e² half-angle, weight (all sum to 1).
struct FootprintSample {
  double radius = 0.0;
  double angle_rad = 0.0;
  double weight = 1.0;
};

/// Concentric rings of 6k samples with Gaussian weights exp(−2r²) times the area each represents.
std::vector<FootprintSample> footprint_pattern(int rings, double extent);

/// The noise-free first echo of one beam: detected, its range and intensity.
struct Echo {
  bool detected = false;
  double range_m = 0.0;
  double intensity = 0.0;
};

/// The first echo above the threshold for a beam leaving origin in direction (unit, o); the footprint
/// spreads about the axis perpendicular_o (unit, ⟂ direction) and its complement.
Echo first_echo(const Scene& scene, const LaserSimulatorParameters& config, const std::vector<FootprintSample>& pattern,
                const Ray& beam_axis, const Vec3& perpendicular_o);

/// A reading as the scanner reports it (REP-117): +inf no echo, −inf closer than min_range_m.
struct BeamReading {
  double range_m = 0.0;
  double intensity = 0.0;
};

/// Adds range noise and outliers (ALG-beam-model) and intensity noise to an echo.
BeamReading noisy_reading(const LaserSimulatorParameters& config, const Echo& echo, Rng& rng);

/// One scan with what only a simulator knows: the pose of b at every beam and the true range.
struct SimulatedScan {
  double t_start_s = 0.0;
  std::vector<BeamReading> readings;
  std::vector<PoseAtTime> beam_poses_b;  ///< true pose of b in o at each beam's time
  std::vector<double> true_ranges_m;     ///< central ray's first surface, +inf within no max_range_m
};

/// The true pose of b in o at a time.
using PoseAt = std::function<PoseAtTime(double t_s)>;

/// A scan starting at t_start_s; beam i is measured at t_start_s + i·beam_time_increment_s.
SimulatedScan simulate_scan(const Scene& scene, const LaserSimulatorParameters& config, const PoseAt& pose_b_at, const Mat4& T_b_from_l,
                            double t_start_s, Rng& rng);

}  // namespace fovx::sim
