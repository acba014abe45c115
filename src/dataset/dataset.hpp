#pragma once
// The dataset format of docs/dataset.md: how recorded or simulated sensor data enter the pipeline. A
// dataset is a directory of text files (JSON manifest, CSV tables) and 8-bit grey PNG images.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fovx/geometry/local_frame.hpp"
#include "fovx/geometry/pose_extrapolation.hpp"
#include "fovx/sensors/camera.hpp"

namespace fovx::dataset {

inline constexpr int kFormatVersion = 1;
/// The largest beam count of a scan and side of an image a dataset may hold (docs/dataset.md).
inline constexpr int kMaxBeamCount = 100000;
inline constexpr int kMaxImageSide = 100000;

struct LaserDescription {
  std::string model;
  int beam_count = 0;
  double first_beam_angle_rad = 0.0;  ///< φ of beam 0, from the viewing axis z towards +x
  double angular_step_rad = 0.0;
  double beam_time_increment_s = 0.0;
  double scan_period_s = 0.0;
  double min_range_m = 0.0;
  double max_range_m = 0.0;
};

struct Manifest {
  std::string name;
  std::string description;
  Geodetic origin;  ///< WGS84 origin of the local NED frame o
  LaserDescription laser;
  std::string camera_model;
  Camera camera;
  Mat4 T_b_from_c = Mat4::Identity();
  Mat4 T_c_from_l = Mat4::Identity();
  bool has_truth = false;
};

/// One scan; readings follow REP-117: nan invalid, +inf no echo within max range, −inf too close.
struct LaserScan {
  int index = 0;
  double t_start_s = 0.0;
  double beam_dt_s = 0.0;
  std::vector<double> ranges_m;
  std::vector<double> intensities;
  int line = 0;  ///< its row of laser/scans.csv; 0 when it was not read from one
};

struct CameraFrame {
  int index = 0;
  double t_exposure_s = 0.0;
  std::filesystem::path image;  ///< absolute, resolved against the dataset directory
};

/// A navigation solution as recorded: WGS84 position, and the same in o for the pipeline.
struct NavigationRecord {
  double t_publish_s = 0.0;
  Geodetic position;
  NavigationSolution solution;  ///< t_o_b_m = ned_from_geodetic(origin, position)
};

struct BeamTruth {
  int scan = 0, beam = 0;
  double t_s = 0.0;
  PoseAtTime pose_b;
  double true_range_m = 0.0;  ///< +inf when the central ray meets nothing within max range
};

struct ExposureTruth {
  int frame = 0;
  double t_s = 0.0;
  PoseAtTime pose_b;
};

struct Truth {
  Mat4 T_b_from_c = Mat4::Identity();
  Mat4 T_c_from_l = Mat4::Identity();
  std::vector<BeamTruth> beams;
  std::vector<ExposureTruth> exposures;
  std::filesystem::path scene_file;
};

struct Dataset {
  std::filesystem::path directory;
  Manifest manifest;
  std::vector<LaserScan> scans;
  std::vector<CameraFrame> frames;
  std::vector<NavigationRecord> navigation;
  std::optional<Truth> truth;
};

/// The fixed file names inside a dataset directory.
namespace files {
inline constexpr const char* manifest = "manifest.json";
inline constexpr const char* scans = "laser/scans.csv";
inline constexpr const char* frames = "camera/frames.csv";
inline constexpr const char* navigation = "navigation.csv";
inline constexpr const char* truth_extrinsics = "truth/extrinsics.json";
inline constexpr const char* truth_beams = "truth/beam_poses.csv";
inline constexpr const char* truth_exposures = "truth/exposure_poses.csv";
inline constexpr const char* truth_scene = "truth/scene.json";
}  // namespace files

}  // namespace fovx::dataset
