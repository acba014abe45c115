#include "fovx/dataset/dataset_writer.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "fovx/core/file_error.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/text_table.hpp"

namespace fovx::dataset {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

std::ofstream open_for_writing(const fs::path& file) {
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  if (!out) throw FileError(file, 0, "", "cannot be written");
  return out;
}

std::string n9(double v) { return format_number(v, 9); }
std::string n12(double v) { return format_number(v, 12); }

std::string pose_cells(const PoseAtTime& p) {
  return n9(p.t_o_b_m.x()) + "," + n9(p.t_o_b_m.y()) + "," + n9(p.t_o_b_m.z()) + "," + n12(p.euler.phi_rad) + "," + n12(p.euler.theta_rad) +
         "," + n12(p.euler.psi_rad);
}

void write_scans(const fs::path& directory, const std::vector<LaserScan>& scans, int beam_count) {
  auto out = open_for_writing(directory / files::scans);
  out << "# one scan per line; beam i was measured at t_start_s + i * beam_dt_s; readings as REP-117\n";
  out << "scan,t_start_s,beam_dt_s";
  for (int i = 0; i < beam_count; ++i) out << ",range_" << i << "_m";
  for (int i = 0; i < beam_count; ++i) out << ",intensity_" << i;
  out << "\n";
  for (const LaserScan& s : scans) {
    out << s.index << "," << n12(s.t_start_s) << "," << n12(s.beam_dt_s);
    for (double r : s.ranges_m) out << "," << format_number(r, 7);
    for (double i : s.intensities) out << "," << format_number(i, 6);
    out << "\n";
  }
}

void write_frames(const fs::path& directory, const std::vector<CameraFrame>& frames) {
  auto out = open_for_writing(directory / files::frames);
  out << "# image: 8-bit grey PNG inside camera/\n";
  out << "frame,t_exposure_s,image\n";
  for (const CameraFrame& f : frames) out << f.index << "," << n12(f.t_exposure_s) << "," << frame_image_name(f.index) << "\n";
}

void write_navigation(const fs::path& directory, const std::vector<NavigationRecord>& records) {
  auto out = open_for_writing(directory / files::navigation);
  out << "# valid at t_valid_s, available from t_publish_s; NED velocity and acceleration; z-y'-x'' Euler angles\n";
  out << "t_valid_s,t_publish_s,lat_deg,lon_deg,h_m,v_north_m_s,v_east_m_s,v_down_m_s,a_north_m_s2,a_east_m_s2,"
         "a_down_m_s2,roll_rad,pitch_rad,yaw_rad,roll_rate_rad_s,pitch_rate_rad_s,yaw_rate_rad_s\n";
  for (const NavigationRecord& r : records) {
    const NavigationSolution& s = r.solution;
    out << n12(s.t_nav_s) << "," << n12(r.t_publish_s) << "," << format_number(r.position.lat_deg, 14) << ","
        << format_number(r.position.lon_deg, 14) << "," << n9(r.position.h_m);
    for (const Vec3* v : {&s.v_o_b_m_s, &s.a_o_b_m_s2}) out << "," << n9(v->x()) << "," << n9(v->y()) << "," << n9(v->z());
    out << "," << n12(s.euler.phi_rad) << "," << n12(s.euler.theta_rad) << "," << n12(s.euler.psi_rad) << ","
        << n12(s.euler_rates.phi_rad_s) << "," << n12(s.euler_rates.theta_rad_s) << "," << n12(s.euler_rates.psi_rad_s) << "\n";
  }
}

bool is_number_array_text(const std::string& text, std::size_t begin, std::size_t end) {
  return text.find_first_not_of("0123456789+-.eE, \n", begin) >= end;
}

// dump(2) with every array of numbers on one line: a rotation reads as three rows. Text inside JSON
// strings is copied unchanged.
std::string readable(const nlohmann::ordered_json& j) {
  const std::string text = j.dump(2);
  std::string out;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"' && (i == 0 || text[i - 1] != '\\')) in_string = !in_string;
    const std::size_t close = c == '[' && !in_string ? text.find_first_of("[]", i + 1) : std::string::npos;
    if (close == std::string::npos || text[close] != ']' || !is_number_array_text(text, i + 1, close)) {
      out += c;
      continue;
    }
    out += '[';
    for (std::size_t k = i + 1; k < close; ++k) {
      if (text[k] == ' ' || text[k] == '\n') continue;
      out += text[k];
      if (text[k] == ',') out += ' ';
    }
    out += ']';
    i = close;
  }
  return out;
}

}  // namespace

nlohmann::ordered_json manifest_json(const Manifest& m) {
  const LaserDescription& l = m.laser;
  const Camera& c = m.camera;
  // The format describes rectangular pixels; what EQ-2.29 leaves of cot 90° in floating point is no shear.
  if (std::abs(c.skew_px) > 1e-9) throw InvalidArgument("camera.skew_px", "the dataset format has no skew");
  json j;
  j["format"] = "fovx-dataset";
  j["format_version"] = kFormatVersion;
  j["name"] = m.name;
  j["description"] = m.description;
  j["frames"] = {{"o", "local North-East-Down, tangent to WGS84 at origin_wgs84"},
                 {"b", "carrier body: x forward, y right, z down"},
                 {"c", "camera: x right, y down, z along the optical axis"},
                 {"l", "laser: scan plane x-z, z the viewing axis, beam angle from z towards +x"}};
  j["origin_wgs84"] = {{"lat_deg", m.origin.lat_deg}, {"lon_deg", m.origin.lon_deg}, {"h_m", m.origin.h_m}};
  j["laser"] = {{"model", l.model},
                {"beam_count", l.beam_count},
                {"first_beam_angle_rad", l.first_beam_angle_rad},
                {"angular_step_rad", l.angular_step_rad},
                {"beam_time_increment_s", l.beam_time_increment_s},
                {"scan_period_s", l.scan_period_s},
                {"min_range_m", l.min_range_m},
                {"max_range_m", l.max_range_m},
                {"invalid_readings",
                 "REP-117: nan = invalid, inf = no echo within max_range_m, -inf = closer "
                 "than min_range_m"},
                {"file", files::scans}};
  j["camera"] = {
      {"model", m.camera_model},
      {"width_px", c.width_px},
      {"height_px", c.height_px},
      {"fx_px", c.fx_px},
      {"fy_px", c.fy_px},
      {"cx_px", c.cx_px},
      {"cy_px", c.cy_px},
      {"distortion_opencv",
       {{"k1", c.distortion.k1}, {"k2", c.distortion.k2}, {"p1", c.distortion.p1}, {"p2", c.distortion.p2}, {"k3", c.distortion.k3}}},
      {"file", files::frames}};
  j["extrinsics"] = {{"T_b_from_c", transform_json(m.T_b_from_c)}, {"T_c_from_l", transform_json(m.T_c_from_l)}};
  j["navigation"] = {{"file", files::navigation}};
  if (m.has_truth) {
    j["truth"] = {{"extrinsics", files::truth_extrinsics},
                  {"beam_poses", files::truth_beams},
                  {"exposure_poses", files::truth_exposures},
                  {"scene", files::truth_scene}};
  }
  return j;
}

std::string frame_image_name(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06d.png", index);
  return name;
}

json transform_json(const Mat4& T) {
  json rotation = json::array();
  for (int r = 0; r < 3; ++r) rotation.push_back({T(r, 0), T(r, 1), T(r, 2)});
  return {{"translation_m", {T(0, 3), T(1, 3), T(2, 3)}}, {"rotation", rotation}};
}

void write_dataset_tables(const fs::path& directory, const Dataset& dataset) {
  auto manifest = open_for_writing(directory / files::manifest);
  manifest << readable(manifest_json(dataset.manifest)) << "\n";
  write_scans(directory, dataset.scans, dataset.manifest.laser.beam_count);
  write_frames(directory, dataset.frames);
  write_navigation(directory, dataset.navigation);
}

void write_truth(const fs::path& directory, const Truth& truth, const nlohmann::json& scene) {
  auto extrinsics = open_for_writing(directory / files::truth_extrinsics);
  extrinsics << readable(json{{"T_b_from_c", transform_json(truth.T_b_from_c)}, {"T_c_from_l", transform_json(truth.T_c_from_l)}}) << "\n";
  auto beams = open_for_writing(directory / files::truth_beams);
  beams << "# true pose of b in o at each beam's measurement time; true_range_m of the beam's central ray\n";
  beams << "scan,beam,t_s,north_m,east_m,down_m,roll_rad,pitch_rad,yaw_rad,true_range_m\n";
  for (const BeamTruth& b : truth.beams) {
    beams << b.scan << "," << b.beam << "," << n12(b.t_s) << "," << pose_cells(b.pose_b) << "," << format_number(b.true_range_m, 9) << "\n";
  }
  auto exposures = open_for_writing(directory / files::truth_exposures);
  exposures << "# true pose of b in o at each exposure\n";
  exposures << "frame,t_s,north_m,east_m,down_m,roll_rad,pitch_rad,yaw_rad\n";
  for (const ExposureTruth& e : truth.exposures) {
    exposures << e.frame << "," << n12(e.t_s) << "," << pose_cells(e.pose_b) << "\n";
  }
  auto scene_out = open_for_writing(directory / files::truth_scene);
  scene_out << readable(json(scene)) << "\n";
}

}  // namespace fovx::dataset
