#pragma once
// A simulation scenario (docs/simulator.md, fixtures/scenarios/*.json): the scene, the sensors and their
// mounting, the navigation noise and the trajectory. Loading checks every value and names file, line and
// field of the first bad one.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "fovx/geometry/local_frame.hpp"
#include "fovx/sim/camera_simulator.hpp"
#include "fovx/sim/laser_simulator.hpp"
#include "fovx/sim/navigation_simulator.hpp"
#include "fovx/sim/scene.hpp"
#include "fovx/sim/trajectory.hpp"

namespace fovx::sim {

struct Mounting {
  Mat4 T_b_from_c = Mat4::Identity();
  Mat4 T_c_from_l = Mat4::Identity();
  Mat4 T_b_from_l() const { return T_b_from_c * T_c_from_l; }
};

/// Views of a calibration target from random rig poses that both sensors see it fully from.
struct TargetViews {
  int count = 30;
  double dwell_s = 1.0;
  double min_distance_m = 1.5;
  double max_distance_m = 3.5;
  double max_offset_rad = 0.4;       ///< of the viewing direction from the target normal
  double max_roll_rad = 0.3;         ///< of the scan plane about the viewing axis
  double min_height_fraction = 0.3;  ///< where the scan plane crosses the black triangle
  double max_height_fraction = 0.7;
};

struct Scenario {
  std::string name;
  std::string description;
  std::uint64_t seed = 1;
  Geodetic origin;
  Scene scene;
  nlohmann::json scene_json;  ///< the scene as written, for truth/scene.json
  LaserSimulatorParameters laser;
  std::string laser_model;
  Camera camera;
  CameraSimParameters camera_sim;
  std::string camera_model;
  NavigationNoise navigation;
  Mounting nominal;       ///< what the dataset's manifest states
  Mounting truth;         ///< what the sensors are really mounted as
  Trajectory trajectory;  ///< for target views: filled by resolve_target_views
  std::optional<TargetViews> target_views;
  std::optional<int> scan_limit;  ///< a shortened variant keeps this many scans (or views)
};

/// The products of a scenario's values that load_scenario bounds (docs/simulator.md, "Limits"): about 70
/// times the meadow's flight of 16 s in laser beams (698 000) and in pixels (1.5e8), so that a run stays
/// within a few gigabytes of disk.
inline constexpr double kMaxBeams = 5e7;
inline constexpr double kMaxPixels = 1e10;

/// Reads a scenario file; throws FileError naming file, line and field. A file with "variant_of" is a
/// shortened variant of a scenario in the same directory: its name, description and scan count replace
/// the base's.
Scenario load_scenario(const std::filesystem::path& file);

/// Reads a scene file (truth/scene.json of a simulated dataset: the scenario's "scene" member); throws
/// FileError naming file, line and field.
Scene load_scene(const std::filesystem::path& file);

/// The scenario file for a name ("meadow") or a path (anything with a '/' or ending in .json).
std::filesystem::path scenario_path(const std::string& name_or_path, const std::filesystem::path& scenario_dir);

/// Draws the rig stations of a target-view scenario (no-op otherwise); an InvalidArgument naming
/// target_views when no pose shows the target fully to both sensors.
void resolve_target_views(Scenario& scenario, Rng& rng);

/// Start times of the scans and exposure times of the frames (a scan must end within the trajectory).
std::vector<double> scan_start_times(const Scenario& scenario);
std::vector<double> exposure_times(const Scenario& scenario);

}  // namespace fovx::sim
