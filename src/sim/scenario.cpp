#include "fovx/sim/scenario.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <system_error>

#include "fovx/core/file_error.hpp"
#include "fovx/core/located_json.hpp"
#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/geometry/rotation.hpp"
#include "fovx/sensors/presets.hpp"

namespace fovx::sim {
namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

EulerAngles euler_deg_from(const JsonField& f) {
  f.require_only_keys({"roll", "pitch", "yaw"});
  return EulerAngles{f["roll"].number_in(-180, 180) * kDeg, f["pitch"].number_in(-90, 90) * kDeg, f["yaw"].number_in(-360, 360) * kDeg};
}

Mat4 transform_from(const JsonField& f) {
  f.require_only_keys({"translation_m", "euler_deg"});
  return homogeneous_transform(rotation_b_from_s(euler_deg_from(f["euler_deg"])), f["translation_m"].vec3());
}

// Where a scene's photographs are: beside its scenario file; none for a scene read from a dataset's truth.
using PhotoDirectory = std::optional<fs::path>;

Texture texture_from(const JsonField& f, const PhotoDirectory& photos) {
  static const std::map<std::string, Texture::Pattern> patterns{{"uniform", Texture::Pattern::uniform},
                                                                {"noise", Texture::Pattern::noise},
                                                                {"checker", Texture::Pattern::checker},
                                                                {"stripes", Texture::Pattern::stripes},
                                                                {"photo", Texture::Pattern::photo}};
  const auto found = patterns.find(f["pattern"].text());
  if (found == patterns.end()) f["pattern"].fail("must be uniform, noise, checker, stripes or photo");
  const bool photo = found->second == Texture::Pattern::photo;
  f.require_only_keys(photo ? std::vector<std::string>{"pattern", "period_m", "contrast", "file", "note"}
                            : std::vector<std::string>{"pattern", "period_m", "contrast"});
  Texture t{found->second, f["period_m"].positive(), f["contrast"].number_in(0, 1), nullptr};
  if (photo && photos) {
    const fs::path file = *photos / f["file"].text();
    try {
      t.photo = std::make_shared<const PhotoTexture>(file, t.period_m);
    } catch (const FileError& e) {
      f["file"].fail(e.what());
    }
  }
  return t;
}

Material material_from(const std::string& name, const JsonField& f, unsigned index, const PhotoDirectory& photos) {
  f.require_only_keys({"remission", "albedo", "luminance", "texture", "note"});
  Material m;
  m.name = name;
  m.remission = f["remission"].number_in(0, 1e4);
  m.albedo = f["albedo"].number_in(0, 1);
  if (const auto l = f.optional("luminance")) m.luminance = l->number_in(0, 1);
  if (const auto t = f.optional("texture")) m.texture = texture_from(*t, photos);
  m.texture_seed = 7919u * (index + 1);
  return m;
}

// A relief the ray cast can march (sim/scene.cpp): at most 16 undulations of at least 1 m wavelength,
// steepest slope Σ 2π·a/λ at most 0.2 (11°): a meadow's relief, not a terrain's.
std::vector<GroundUndulation> undulations_from(const JsonField& f) {
  const std::vector<JsonField> elements = f.elements();
  if (elements.size() > 16) f.fail("has more than 16 undulations");
  GroundPlane relief;
  for (const JsonField& e : elements) {
    e.require_only_keys({"amplitude_m", "wavelength_m", "direction_deg", "phase_deg"});
    relief.undulations.push_back(ground_undulation(e["amplitude_m"].number_in(0, 100), e["wavelength_m"].number_in(1, 1e5),
                                                   e["direction_deg"].number_in(-360, 360) * kDeg,
                                                   e["phase_deg"].number_in(-360, 360) * kDeg));
  }
  const double steepest = relief.steepest_slope();
  if (steepest > 0.2) f.fail("is steeper than a meadow: its slopes add up to " + std::to_string(steepest) + " > 0.2");
  return relief.undulations;
}

class SceneReader {
public:
  SceneReader(Scene& scene, PhotoDirectory photos) : scene_(scene), photos_(std::move(photos)) {}

  void materials(const JsonField& f) {
    for (const std::string& name : f.keys()) {
      material_index_[name] = static_cast<int>(scene_.materials.size());
      scene_.materials.push_back(material_from(name, f[name], static_cast<unsigned>(scene_.materials.size()), photos_));
    }
    if (scene_.materials.empty()) f.fail("must define at least one material");
  }

  int material(const JsonField& f) const {
    const auto found = material_index_.find(f.text());
    if (found == material_index_.end()) f.fail("names no material of scene/materials: '" + f.text() + "'");
    return found->second;
  }

  void object(const JsonField& f) {
    const std::string type = f["type"].text();
    if (type == "ground") {
      f.require_only_keys({"type", "material", "down_m", "undulations"});
      GroundPlane g{f["down_m"].number(), material(f["material"]), {}};
      if (const auto u = f.optional("undulations")) g.undulations = undulations_from(*u);
      scene_.grounds.push_back(g);
    } else if (type == "box") {
      f.require_only_keys({"type", "material", "center_o_m", "size_m", "yaw_deg"});
      const Vec3 size = f["size_m"].vec3();
      if (size.minCoeff() <= 0.0) f["size_m"].fail("every side must be > 0");
      const double yaw = f.has("yaw_deg") ? f["yaw_deg"].number() * kDeg : 0.0;
      scene_.boxes.push_back(Box{f["center_o_m"].vec3(), 0.5 * size, yaw, material(f["material"])});
    } else if (type == "cylinder") {
      f.require_only_keys({"type", "material", "base_o_m", "radius_m", "height_m"});
      scene_.cylinders.push_back(
          VerticalCylinder{f["base_o_m"].vec3(), f["radius_m"].positive(), f["height_m"].positive(), material(f["material"])});
    } else if (type == "patch") {
      f.require_only_keys({"type", "material", "center_o_m", "half_u_o_m", "half_v_o_m", "on_ground"});
      Patch p{f["center_o_m"].vec3(), f["half_u_o_m"].vec3(), f["half_v_o_m"].vec3(), material(f["material"]),
              f.has("on_ground") && f["on_ground"].flag()};
      if (p.half_u_o_m.cross(p.half_v_o_m).norm() < 1e-12) f.fail("half_u_o_m and half_v_o_m must span a plane");
      if (p.on_ground && (p.half_u_o_m.z() != 0.0 || p.half_v_o_m.z() != 0.0)) {
        f["on_ground"].fail("needs horizontal half_u_o_m and half_v_o_m (the patch lies on the ground)");
      }
      scene_.patches.push_back(p);
    } else if (type == "fence") {
      f.require_only_keys(
          {"type", "material", "start_o_m", "end_o_m", "height_m", "post_spacing_m", "post_width_m", "bar_count", "bar_thickness_m"});
      FenceLayout layout{f["start_o_m"].vec3(),           f["end_o_m"].vec3(),          f["height_m"].positive(),
                         f["post_spacing_m"].positive(),  f["post_width_m"].positive(), f["bar_count"].integer_in(0, 100),
                         f["bar_thickness_m"].positive(), material(f["material"])};
      if ((layout.end_o_m - layout.start_o_m).norm() <= 0.0) f["end_o_m"].fail("must differ from start_o_m");
      if (!(std::ceil((layout.end_o_m - layout.start_o_m).norm() / layout.post_spacing_m) <= kMaxFenceSpans)) {
        f["post_spacing_m"].fail("gives more than 100 000 spans between posts");
      }
      scene_.box_groups.push_back(fence_boxes(layout));
    } else if (type == "triangle_target") {
      target(f);
    } else {
      f["type"].fail("must be ground, box, cylinder, patch, fence or triangle_target, not '" + type + "'");
    }
  }

private:
  void target(const JsonField& f) {
    f.require_only_keys({"type", "pose", "base_m", "height_m", "border_m", "strip_width_m", "checker", "materials"});
    TriangleTarget t;
    t.T_o_from_t = transform_from(f["pose"]);
    t.base_m = f["base_m"].positive();
    t.height_m = f["height_m"].positive();
    t.border_m = f["border_m"].non_negative();
    t.strip_width_m = f["strip_width_m"].non_negative();
    const JsonField checker = f["checker"];
    checker.require_only_keys({"rows", "cols", "square_m", "center_y_m"});
    t.checker_rows = checker["rows"].integer_in(0, 100);
    t.checker_cols = checker["cols"].integer_in(0, 100);
    t.checker_square_m = checker["square_m"].positive();
    t.checker_center_y_m = checker["center_y_m"].number_in(0, t.height_m);
    const JsonField m = f["materials"];
    m.require_only_keys({"black", "white", "reflector"});
    t.black = material(m["black"]);
    t.white = material(m["white"]);
    t.reflector = material(m["reflector"]);
    scene_.targets.push_back(t);
  }

  Scene& scene_;
  PhotoDirectory photos_;
  std::map<std::string, int> material_index_;
};

Scene scene_from(const JsonField& f, const PhotoDirectory& photos) {
  f.require_only_keys({"materials", "objects", "sky", "lighting"});
  Scene scene;
  SceneReader reader(scene, photos);
  reader.materials(f["materials"]);
  for (const JsonField& object : f["objects"].elements()) reader.object(object);
  if (const auto sky = f.optional("sky")) {
    sky->require_only_keys({"horizon_grey", "zenith_grey"});
    scene.sky = Sky{(*sky)["horizon_grey"].number_in(0, 1), (*sky)["zenith_grey"].number_in(0, 1)};
  }
  if (const auto light = f.optional("lighting")) {
    light->require_only_keys({"sun_direction_o", "ambient"});
    const Vec3 sun = (*light)["sun_direction_o"].vec3();
    if (sun.norm() < 1e-9) (*light)["sun_direction_o"].fail("must not be the zero vector");
    scene.lighting = Lighting{sun.normalized(), (*light)["ambient"].number_in(0, 1)};
  }
  return scene;
}

BeamModel beam_model_from(const JsonField& f, double max_range_m) {
  f.require_only_keys({"sigma_hit_m", "lambda_short_per_m", "w_hit", "w_short", "w_max", "w_rand"});
  BeamModel m{max_range_m,
              f["sigma_hit_m"].positive(),
              f["lambda_short_per_m"].positive(),
              f["w_hit"].number_in(0, 1),
              f["w_short"].number_in(0, 1),
              f["w_max"].number_in(0, 1),
              f["w_rand"].number_in(0, 1)};
  if (std::abs(m.w_hit + m.w_short + m.w_max + m.w_rand - 1.0) > 1e-9) f.fail("the weights w_* must sum to 1");
  return m;
}

// The limits of docs/simulator.md ("Limits"): a scenario describes at most an hour of flight or of a
// station's dwell, sampled at most at 1 kHz, so that no file of a few bytes asks for an endless run.
constexpr double kMaxDurationS = 3600.0;
constexpr double kMaxRateHz = 1000.0;

double optional_number(const JsonField& f, const std::string& key, double fallback, double lo, double hi) {
  return f.has(key) ? f[key].number_in(lo, hi) : fallback;
}

LaserSimulatorParameters laser_from(const JsonField& f, std::string& model) {
  f.require_only_keys({"preset", "field_of_view_deg", "beam_count", "scan_rate_hz", "max_range_m", "min_range_m",
                       "divergence_full_angle_rad", "footprint_rings", "footprint_extent", "intensity_scale", "detection_threshold",
                       "echo_separation_m", "intensity_noise_relative", "beam_model", "far_range_noise"});
  if (f["preset"].text() != "hokuyo_utm_30lx") f["preset"].fail("the only laser preset is hokuyo_utm_30lx");
  const LineScannerPreset p = hokuyo_utm_30lx();
  model = std::string(p.name);
  const double fov = optional_number(f, "field_of_view_deg", p.field_of_view_rad / kDeg, 1e-3, 360) * kDeg;
  LaserSimulatorParameters c;
  c.beam_count = f.has("beam_count") ? f["beam_count"].integer_in(1, 100000) : p.beam_count;
  c.scan_rate_hz = f.has("scan_rate_hz") ? f["scan_rate_hz"].positive_at_most(kMaxRateHz) : p.scan_rate_hz;
  c.max_range_m = f.has("max_range_m") ? f["max_range_m"].positive() : p.max_range_m;
  c.min_range_m = optional_number(f, "min_range_m", 0.1, 0, c.max_range_m);
  c.angular_step_rad = c.beam_count > 1 ? fov / (c.beam_count - 1) : 0.0;
  c.first_beam_angle_rad = -0.5 * fov;
  c.beam_time_increment_s = c.angular_step_rad / (2.0 * std::numbers::pi * c.scan_rate_hz);
  c.divergence_full_angle_rad = f["divergence_full_angle_rad"].number_in(0, 0.5);
  c.footprint_rings = f["footprint_rings"].integer_in(0, 20);
  c.footprint_extent = f["footprint_extent"].number_in(0.1, 4);
  c.intensity_scale = f["intensity_scale"].positive();
  c.detection_threshold = f["detection_threshold"].positive();
  c.echo_separation_m = f["echo_separation_m"].positive();
  c.intensity_noise_relative = f["intensity_noise_relative"].number_in(0, 1);
  c.beam_model = beam_model_from(f["beam_model"], c.max_range_m);
  if (const auto far = f.optional("far_range_noise")) {
    far->require_only_keys({"beyond_m", "sigma_hit_m"});
    c.far_noise_beyond_m = (*far)["beyond_m"].number_in(0, c.max_range_m);
    c.far_sigma_hit_m = (*far)["sigma_hit_m"].positive();
  }
  return c;
}

struct SimulatedCamera {
  Camera camera;
  CameraSimParameters exposures;
};

SimulatedCamera camera_from(const JsonField& f, std::string& model) {
  f.require_only_keys({"preset", "width_px", "height_px", "focal_length_px", "frame_rate_hz", "first_exposure_s", "pixel_noise_grey",
                       "distortion_opencv", "max_range_m", "integrate_pixel_footprint", "blur_sigma_px", "natural_vignetting"});
  if (f["preset"].text() != "imagingsource_dmk_21f04") {
    f["preset"].fail("the only camera preset is imagingsource_dmk_21f04");
  }
  const CameraPreset p = imagingsource_dmk_21f04();
  model = std::string(p.name);
  CameraSimParameters e;
  const int width_px = f.has("width_px") ? f["width_px"].integer_in(1, 20000) : p.width_px;
  const int height_px = f.has("height_px") ? f["height_px"].integer_in(1, 20000) : p.height_px;
  const double focal_length_px = f.has("focal_length_px") ? f["focal_length_px"].positive() : p.focal_length_px;
  e.frame_rate_hz = f.has("frame_rate_hz") ? f["frame_rate_hz"].positive_at_most(kMaxRateHz) : p.frame_rate_hz;
  OpenCvDistortion distortion;
  e.first_exposure_s = f["first_exposure_s"].non_negative();
  e.pixel_noise_grey = f["pixel_noise_grey"].number_in(0, 128);
  e.max_range_m = optional_number(f, "max_range_m", 500.0, 1.0, 1e6);
  e.integrate_pixel_footprint = f.has("integrate_pixel_footprint") && f["integrate_pixel_footprint"].flag();
  e.blur_sigma_px = optional_number(f, "blur_sigma_px", 0.0, 0.0, 10.0);
  e.natural_vignetting = f.has("natural_vignetting") && f["natural_vignetting"].flag();
  if (const auto d = f.optional("distortion_opencv")) {
    d->require_only_keys({"k1", "k2", "p1", "p2", "k3"});
    distortion = OpenCvDistortion{(*d)["k1"].number_in(-2, 2), (*d)["k2"].number_in(-2, 2), (*d)["p1"].number_in(-0.1, 0.1),
                                  (*d)["p2"].number_in(-0.1, 0.1), (*d)["k3"].number_in(-2, 2)};
  }
  // The simulated camera is the dissertation's: square pixels of the preset's pitch, axes at 90° (EQ-2.29).
  CameraIntrinsics in;
  in.camera_constant_m = focal_length_px * in.pixel_pitch_x_m;
  in.pixel_pitch_y_m = in.pixel_pitch_x_m;
  in.x0_px = 0.5 * (width_px - 1);
  in.y0_px = 0.5 * (height_px - 1);
  return SimulatedCamera{camera_from_interior_orientation(in, width_px, height_px, distortion), e};
}

Vec3 vec3_within(const JsonField& f, double hi, double scale) {
  const Vec3 v = f.vec3();
  if (v.minCoeff() < 0.0 || v.maxCoeff() > hi) f.fail("every component must lie in [0, " + std::to_string(static_cast<int>(hi)) + "]");
  return scale * v;
}

CorrelatedNavigationError correlated_navigation_from(const JsonField& f) {
  f.require_only_keys({"position_sigma_m", "position_time_constant_s", "attitude_sigma_deg", "attitude_time_constant_s"});
  return CorrelatedNavigationError{
      CorrelatedError{vec3_within(f["position_sigma_m"], 1e4, 1.0), f["position_time_constant_s"].number_in(1e-3, 1e6)},
      CorrelatedError{vec3_within(f["attitude_sigma_deg"], 90, kDeg), f["attitude_time_constant_s"].number_in(1e-3, 1e6)}};
}

NavigationNoise navigation_from(const JsonField& f) {
  f.require_only_keys({"rate_hz", "latency_s", "sigma_position_m", "sigma_velocity_m_s", "sigma_acceleration_m_s2", "sigma_attitude_deg",
                       "sigma_attitude_rate_deg_s", "correlated"});
  NavigationNoise noise{f["rate_hz"].positive_at_most(kMaxRateHz),
                        f["latency_s"].number_in(0, 10),
                        f["sigma_position_m"].non_negative(),
                        f["sigma_velocity_m_s"].non_negative(),
                        f["sigma_acceleration_m_s2"].non_negative(),
                        f["sigma_attitude_deg"].number_in(0, 90) * kDeg,
                        f["sigma_attitude_rate_deg_s"].number_in(0, 1000) * kDeg,
                        std::nullopt};
  if (const auto c = f.optional("correlated")) noise.correlated = correlated_navigation_from(*c);
  return noise;
}

Oscillation oscillation_from(const JsonField& f) {
  static const std::map<std::string, Oscillation::Axis> axes{{"north", Oscillation::Axis::north}, {"east", Oscillation::Axis::east},
                                                             {"down", Oscillation::Axis::down},   {"roll", Oscillation::Axis::roll},
                                                             {"pitch", Oscillation::Axis::pitch}, {"yaw", Oscillation::Axis::yaw}};
  const auto found = axes.find(f["axis"].text());
  if (found == axes.end()) f["axis"].fail("must be north, east, down, roll, pitch or yaw");
  const bool angular = found->second >= Oscillation::Axis::roll;
  const std::string amplitude_key = angular ? "amplitude_deg" : "amplitude_m";
  f.require_only_keys({"axis", amplitude_key, "period_s", "phase_deg"});
  const double amplitude = f[amplitude_key].number_in(-1e4, 1e4) * (angular ? kDeg : 1.0);
  return Oscillation{found->second, amplitude, f["period_s"].positive(), f["phase_deg"].number() * kDeg};
}

Trajectory flight_from(const JsonField& f) {
  f.require_only_keys({"kind", "duration_s", "start_o_m", "velocity_o_m_s", "attitude_deg", "oscillations"});
  Trajectory t;
  t.is_flight = true;
  t.duration_s = f["duration_s"].positive_at_most(kMaxDurationS);
  t.flight.start_o_m = f["start_o_m"].vec3();
  t.flight.velocity_o_m_s = f["velocity_o_m_s"].vec3();
  t.flight.mean_attitude = euler_deg_from(f["attitude_deg"]);
  if (const auto list = f.optional("oscillations")) {
    for (const JsonField& o : list->elements()) t.flight.oscillations.push_back(oscillation_from(o));
  }
  return t;
}

Trajectory stations_from(const JsonField& f) {
  f.require_only_keys({"kind", "dwell_s", "stations"});
  Trajectory t;
  t.is_flight = false;
  t.station_dwell_s = f["dwell_s"].positive_at_most(kMaxDurationS);
  for (const JsonField& s : f["stations"].elements()) {
    s.require_only_keys({"position_o_m", "attitude_deg"});
    const double begin = t.station_dwell_s * static_cast<double>(t.stations.size());
    t.stations.push_back(Station{begin, PoseAtTime{s["position_o_m"].vec3(), euler_deg_from(s["attitude_deg"])}});
  }
  if (t.stations.empty()) f["stations"].fail("must list at least one station");
  t.duration_s = t.station_dwell_s * static_cast<double>(t.stations.size());
  return t;
}

TargetViews target_views_from(const JsonField& f, const Scene& scene) {
  f.require_only_keys({"kind", "count", "dwell_s", "distance_m", "max_offset_deg", "max_roll_deg", "height_fraction"});
  if (scene.targets.empty()) f.fail("target_views needs a triangle_target in the scene");
  TargetViews v;
  v.count = f["count"].integer_in(1, 10000);
  v.dwell_s = f["dwell_s"].positive_at_most(kMaxDurationS);
  const auto distance = f["distance_m"].elements();
  if (distance.size() != 2) f["distance_m"].fail("must be [min, max]");
  v.min_distance_m = distance[0].positive();
  v.max_distance_m = distance[1].number_in(v.min_distance_m, 1e3);
  v.max_offset_rad = f["max_offset_deg"].number_in(0, 80) * kDeg;
  v.max_roll_rad = f["max_roll_deg"].number_in(0, 80) * kDeg;
  const auto fraction = f["height_fraction"].elements();
  if (fraction.size() != 2) f["height_fraction"].fail("must be [min, max]");
  v.min_height_fraction = fraction[0].number_in(0, 1);
  v.max_height_fraction = fraction[1].number_in(v.min_height_fraction, 1);
  return v;
}

Scenario variant_from(const fs::path& file, const JsonField& root) {
  root.require_only_keys({"scenario", "description", "variant_of", "scans"});
  const int scans = root["scans"].integer_in(1, 1000000);
  const fs::path base_file = file.parent_path() / (root["variant_of"].text() + ".json");
  std::error_code lookup;
  const bool found = fs::exists(base_file, lookup);
  if (lookup) root["variant_of"].fail("names a file that cannot be looked up (" + lookup.message() + "): " + base_file.string());
  if (!found) root["variant_of"].fail("names no scenario file: " + base_file.string());
  if (read_located_json(base_file).root.contains("variant_of")) root["variant_of"].fail("must name a full scenario, not a variant");
  Scenario s = load_scenario(base_file);
  s.name = root["scenario"].text();
  s.description = root["description"].text();
  s.scan_limit = scans;
  return s;
}

}  // namespace

Scene load_scene(const fs::path& file) {
  const LocatedJson doc = read_located_json(file);
  return scene_from(JsonField::root_of(doc), std::nullopt);
}

// The limits bound each value; their products (kMaxBeams, kMaxPixels) bound the run (a scenario of
// values each within its limit can otherwise grow past 2 GB).
void require_bounded_work(const Scenario& s, const JsonField& trajectory) {
  const double duration_s = s.trajectory.duration_s;
  if (!(duration_s <= kMaxDurationS)) trajectory.fail("lasts " + std::to_string(duration_s) + " s in all; at most 3600 s");
  const double beams = duration_s * s.laser.scan_rate_hz * s.laser.beam_count;
  if (!(beams <= kMaxBeams)) {
    trajectory.fail("asks for " + std::to_string(beams) + " laser beams (duration x scan_rate_hz x beam_count); at most 5e7");
  }
  const double pixels = duration_s * s.camera_sim.frame_rate_hz * s.camera.width_px * s.camera.height_px;
  if (!(pixels <= kMaxPixels)) {
    trajectory.fail("asks for " + std::to_string(pixels) + " pixels (duration x frame_rate_hz x width x height); at most 1e10");
  }
}

Scenario load_scenario(const fs::path& file) {
  const LocatedJson doc = read_located_json(file);
  const JsonField root = JsonField::root_of(doc);
  if (root.has("variant_of")) return variant_from(file, root);
  root.require_only_keys(
      {"scenario", "description", "seed", "origin_wgs84", "laser", "camera", "mounting", "navigation", "trajectory", "scene", "notes"});
  Scenario s;
  s.name = root["scenario"].text();
  s.description = root["description"].text();
  s.seed = static_cast<std::uint64_t>(root["seed"].integer_in(0, 2147483647));
  const JsonField origin = root["origin_wgs84"];
  s.origin = Geodetic{origin["lat_deg"].number_in(-85, 85), origin["lon_deg"].number_in(-180, 180), origin["h_m"].number_in(-1000, 10000)};
  s.scene = scene_from(root["scene"], file.parent_path());
  s.scene_json = doc.root["scene"];
  s.laser = laser_from(root["laser"], s.laser_model);
  const SimulatedCamera camera = camera_from(root["camera"], s.camera_model);
  s.camera = camera.camera;
  s.camera_sim = camera.exposures;
  s.navigation = navigation_from(root["navigation"]);
  const JsonField mounting = root["mounting"];
  mounting.require_only_keys({"T_b_from_c", "T_c_from_l", "true_T_b_from_c", "true_T_c_from_l"});
  s.nominal = Mounting{transform_from(mounting["T_b_from_c"]), transform_from(mounting["T_c_from_l"])};
  s.truth = s.nominal;
  if (const auto t = mounting.optional("true_T_b_from_c")) s.truth.T_b_from_c = transform_from(*t);
  if (const auto t = mounting.optional("true_T_c_from_l")) s.truth.T_c_from_l = transform_from(*t);
  const JsonField trajectory = root["trajectory"];
  const std::string kind = trajectory["kind"].text();
  if (kind == "flight") {
    s.trajectory = flight_from(trajectory);
  } else if (kind == "stations") {
    s.trajectory = stations_from(trajectory);
  } else if (kind == "target_views") {
    s.target_views = target_views_from(trajectory, s.scene);
    s.trajectory.is_flight = false;
    s.trajectory.station_dwell_s = s.target_views->dwell_s;
    s.trajectory.duration_s = s.target_views->dwell_s * s.target_views->count;
  } else {
    trajectory["kind"].fail("must be flight, stations or target_views");
  }
  require_bounded_work(s, trajectory);
  return s;
}

fs::path scenario_path(const std::string& name_or_path, const fs::path& scenario_dir) {
  const bool is_path =
      name_or_path.find('/') != std::string::npos || (name_or_path.size() > 5 && name_or_path.substr(name_or_path.size() - 5) == ".json");
  return is_path ? fs::path(name_or_path) : scenario_dir / (name_or_path + ".json");
}

namespace {

// Instants first + k / rate before the end of a flight (less 1 ns against rounding), or one per station
// at the given fraction of its dwell.
std::vector<double> sampling_times(const Trajectory& t, double station_fraction, double first_s, double rate_hz) {
  std::vector<double> times;
  if (!t.is_flight) {
    for (const Station& station : t.stations) times.push_back(station.t_begin_s + station_fraction * t.station_dwell_s);
    return times;
  }
  for (int k = 0;; ++k) {
    const double time = first_s + k / rate_hz;
    if (time >= t.duration_s - 1e-9) return times;
    times.push_back(time);
  }
}

}  // namespace

// 16.15 s at 40 Hz from t = 0 gives 646 scans, as §4.6.2 has it.
std::vector<double> scan_start_times(const Scenario& s) { return sampling_times(s.trajectory, 0.25, 0.0, s.laser.scan_rate_hz); }

std::vector<double> exposure_times(const Scenario& s) {
  return sampling_times(s.trajectory, 0.5, s.camera_sim.first_exposure_s, s.camera_sim.frame_rate_hz);
}

}  // namespace fovx::sim
