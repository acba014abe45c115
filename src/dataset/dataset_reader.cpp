#include "fovx/dataset/dataset_reader.hpp"

#include <cmath>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <system_error>

#include "fovx/core/file_error.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/located_json.hpp"
#include "fovx/core/require.hpp"
#include "fovx/core/text_table.hpp"
#include "fovx/dataset/frame_image.hpp"

namespace fovx::dataset {
namespace {

namespace fs = std::filesystem;

Mat4 transform_from(const JsonField& f) {
  Mat4 T = Mat4::Identity();
  T.topRightCorner<3, 1>() = f["translation_m"].vec3();
  const auto rows = f["rotation"].elements();
  if (rows.size() != 3) f["rotation"].fail("must hold 3 rows of 3 numbers");
  for (int r = 0; r < 3; ++r) T.block<1, 3>(r, 0) = rows[static_cast<std::size_t>(r)].vec3().transpose();
  try {
    require_rigid_transform(T, f.pointer());
  } catch (const InvalidArgument&) {
    f["rotation"].fail("is not a rotation (orthonormal, det +1 within 1e-8)");
  }
  return T;
}

Geodetic geodetic_from(const JsonField& f) {
  return Geodetic{f["lat_deg"].number_in(-90, 90), f["lon_deg"].number_in(-180, 180), f["h_m"].number()};
}

LaserDescription laser_from(const JsonField& f) {
  LaserDescription l;
  l.model = f.has("model") ? f["model"].text() : "";
  l.beam_count = f["beam_count"].integer_in(1, kMaxBeamCount);
  l.first_beam_angle_rad = f["first_beam_angle_rad"].number_in(-std::numbers::pi, std::numbers::pi);
  // Either sign: a scanner may turn from −x towards +x or back (a ROS LaserScan's positive increment).
  l.angular_step_rad = f["angular_step_rad"].number_in(-std::numbers::pi, std::numbers::pi);
  if (l.angular_step_rad == 0.0) f["angular_step_rad"].fail("must not be 0");
  l.beam_time_increment_s = f["beam_time_increment_s"].non_negative();
  l.scan_period_s = f["scan_period_s"].positive();
  l.min_range_m = f["min_range_m"].non_negative();
  l.max_range_m = f["max_range_m"].positive();
  if (l.max_range_m <= l.min_range_m) f["max_range_m"].fail("must exceed min_range_m");
  return l;
}

Camera camera_from(const JsonField& f) {
  Camera c;
  c.width_px = f["width_px"].integer_in(1, kMaxImageSide);
  c.height_px = f["height_px"].integer_in(1, kMaxImageSide);
  c.fx_px = f["fx_px"].positive();
  c.fy_px = f["fy_px"].positive();
  c.cx_px = f["cx_px"].number();
  c.cy_px = f["cy_px"].number();
  if (const auto d = f.optional("distortion_opencv")) {
    c.distortion =
        OpenCvDistortion{(*d)["k1"].number(), (*d)["k2"].number(), (*d)["p1"].number(), (*d)["p2"].number(), (*d)["k3"].number()};
  }
  return c;
}

Manifest manifest_from(const LocatedJson& doc) {
  const JsonField root = JsonField::root_of(doc);
  if (root["format"].text() != "fovx-dataset") root["format"].fail("must be \"fovx-dataset\"");
  const int version = root["format_version"].integer_in(1, 1000);
  if (version != kFormatVersion) {
    root["format_version"].fail("version " + std::to_string(version) + " is not supported (this reader: " + std::to_string(kFormatVersion) +
                                ")");
  }
  Manifest m;
  m.name = root["name"].text();
  m.description = root.has("description") ? root["description"].text() : "";
  m.origin = geodetic_from(root["origin_wgs84"]);
  m.laser = laser_from(root["laser"]);
  m.camera_model = root["camera"].has("model") ? root["camera"]["model"].text() : "";
  m.camera = camera_from(root["camera"]);
  m.T_b_from_c = transform_from(root["extrinsics"]["T_b_from_c"]);
  m.T_c_from_l = transform_from(root["extrinsics"]["T_c_from_l"]);
  m.has_truth = root.has("truth");
  return m;
}

// The cells of one row, read with the column names for messages; any problem marks the row bad.
class RowCells {
public:
  RowCells(const TextTableReader& table, const TextRow& row, DatasetReport& report) : table_(table), row_(row), report_(report) {
    if (row.cells.size() != table.header().size()) {
      problem("", "has " + std::to_string(row.cells.size()) + " cells, the header names " + std::to_string(table.header().size()));
    }
  }
  bool ok() const { return ok_; }
  double number(std::size_t column) {
    if (!ok_) return 0.0;
    const auto v = parse_number(row_.cells[column]);
    if (!v) problem(table_.header()[column], "'" + row_.cells[column] + "' is not a number");
    return v.value_or(0.0);
  }
  double finite(std::size_t column) {
    const double v = number(column);
    if (ok_ && !std::isfinite(v)) problem(table_.header()[column], "must be finite");
    return v;
  }
  int integer(std::size_t column) {
    const double v = finite(column);
    if (ok_ && (v != std::floor(v) || std::abs(v) > 1e9)) problem(table_.header()[column], "must be an integer");
    return ok_ ? static_cast<int>(v) : 0;
  }
  void problem(const std::string& field, const std::string& reason) {
    report_.problems.push_back(file_error_message(table_.file(), row_.line, field, reason));
    ok_ = false;
  }

private:
  const TextTableReader& table_;
  const TextRow& row_;
  DatasetReport& report_;
  bool ok_ = true;
};

bool header_is(const TextTableReader& table, const std::vector<std::string>& expected, DatasetReport& report) {
  if (table.header() == expected) return true;
  std::string list;
  for (const auto& e : expected) list += (list.empty() ? "" : ",") + e;
  report.problems.push_back(file_error_message(table.file(), 0, "", "the header must be: " + list));
  return false;
}

std::vector<std::string> scan_header(int beams) {
  std::vector<std::string> h{"scan", "t_start_s", "beam_dt_s"};
  for (int i = 0; i < beams; ++i) h.push_back("range_" + std::to_string(i) + "_m");
  for (int i = 0; i < beams; ++i) h.push_back("intensity_" + std::to_string(i));
  return h;
}

void count_reading(double r, const LaserDescription& laser, RowCells& cells, std::size_t column, ReadingCounts& n) {
  if (std::isnan(r))
    ++n.invalid_nan;
  else if (r == INFINITY)
    ++n.no_echo_inf;
  else if (r == -INFINITY)
    ++n.too_close_neg_inf;
  else if (r < 0.0 || r > laser.max_range_m)
    cells.problem("", "range in column " + std::to_string(column + 1) + " is outside [0, max_range_m]: " + format_number(r, 9));
  else
    ++n.valid;
}

std::vector<LaserScan> scans_from(const Dataset& so_far, const RowReceivers& receivers, DatasetReport& report) {
  const fs::path& dir = so_far.directory;
  const LaserDescription& laser = so_far.manifest.laser;
  TextTableReader table(dir / files::scans);
  std::vector<LaserScan> scans;
  if (!header_is(table, scan_header(laser.beam_count), report)) return scans;
  const auto n = static_cast<std::size_t>(laser.beam_count);
  for (TextRow row; table.next_row(row);) {
    RowCells cells(table, row, report);
    LaserScan s;
    s.line = row.line;
    s.index = cells.integer(0);
    s.t_start_s = cells.finite(1);
    s.beam_dt_s = cells.finite(2);
    if (cells.ok() && s.beam_dt_s < 0.0) cells.problem("beam_dt_s", "must be ≥ 0");
    if (cells.ok() && !scans.empty() && s.t_start_s <= scans.back().t_start_s) {
      cells.problem("t_start_s", "must increase from scan to scan");
    }
    ReadingCounts counts;
    s.ranges_m.reserve(n);
    s.intensities.reserve(n);
    for (std::size_t i = 0; i < n && cells.ok(); ++i) {
      const double r = cells.number(3 + i);
      count_reading(r, laser, cells, 3 + i, counts);
      s.ranges_m.push_back(r);
    }
    for (std::size_t i = 0; i < n && cells.ok(); ++i) {
      const double intensity = cells.finite(3 + n + i);
      if (cells.ok() && intensity < 0.0) cells.problem(table.header()[3 + n + i], "must be ≥ 0");
      s.intensities.push_back(intensity);
    }
    if (!cells.ok()) {
      ++report.skipped_rows;
      continue;
    }
    report.readings.valid += counts.valid;
    report.readings.invalid_nan += counts.invalid_nan;
    report.readings.no_echo_inf += counts.no_echo_inf;
    report.readings.too_close_neg_inf += counts.too_close_neg_inf;
    if (receivers.scan) {
      scans.push_back(LaserScan{s.index, s.t_start_s, s.beam_dt_s, {}, {}, s.line});
      receivers.scan(so_far, std::move(s));
    } else {
      scans.push_back(std::move(s));
    }
  }
  if (scans.empty() && report.problems.empty()) report.problems.push_back(file_error_message(table.file(), 0, "", "holds no scan"));
  return scans;
}

void verify_image(const CameraFrame& frame, const Camera& camera, RowCells& cells) {
  const std::string problem = frame_image_problem(cv::imread(frame.image.string(), cv::IMREAD_UNCHANGED), camera);
  if (!problem.empty()) cells.problem("image", frame.image.string() + " " + problem);
}

// Why the image cannot be read, or "" when it is a regular file. The name comes from frames.csv: one the
// file system cannot look up (too long, a symlink loop) is a problem of its row, not an exception.
std::string image_file_problem(const fs::path& image) {
  std::error_code lookup;
  const fs::file_status status = fs::status(image, lookup);
  if (status.type() == fs::file_type::not_found) return image.string() + " does not exist";
  if (lookup) return image.string() + " cannot be looked up: " + lookup.message();
  if (!fs::is_regular_file(status)) return image.string() + " is not a regular file";
  return "";
}

std::vector<CameraFrame> frames_from(const fs::path& dir, const Camera& camera, const ReadOptions& options, DatasetReport& report) {
  TextTableReader table(dir / files::frames);
  std::vector<CameraFrame> frames;
  if (!header_is(table, {"frame", "t_exposure_s", "image"}, report)) return frames;
  for (TextRow row; table.next_row(row);) {
    RowCells cells(table, row, report);
    CameraFrame f;
    f.index = cells.integer(0);
    f.t_exposure_s = cells.finite(1);
    if (cells.ok() && !frames.empty() && f.t_exposure_s <= frames.back().t_exposure_s) {
      cells.problem("t_exposure_s", "must increase from frame to frame");
    }
    const fs::path name = cells.ok() ? fs::path(row.cells[2]) : fs::path();
    if (cells.ok() && (name.empty() || name != name.filename() || name == "." || name == "..")) {
      cells.problem("image", "'" + row.cells[2] + "' must be a file name inside camera/, not a path");
    }
    if (cells.ok()) {
      f.image = dir / "camera" / name;
      if (const std::string problem = image_file_problem(f.image); !problem.empty())
        cells.problem("image", problem);
      else if (options.verify_images) {
        verify_image(f, camera, cells);
        ++report.images_checked;
      }
    }
    if (!cells.ok()) {
      ++report.skipped_rows;
      continue;
    }
    frames.push_back(f);
  }
  return frames;
}

std::vector<NavigationRecord> navigation_from(const Dataset& so_far, const RowReceivers& receivers, DatasetReport& report) {
  NavigationRows rows(so_far.directory, so_far.manifest.origin, report);
  std::vector<NavigationRecord> records;
  for (NavigationRecord r; rows.next(r);) {
    if (receivers.navigation)
      receivers.navigation(so_far, r);
    else
      records.push_back(r);
  }
  return records;
}

PoseAtTime pose_from(RowCells& cells, std::size_t first) {
  PoseAtTime p;
  p.t_o_b_m = Vec3(cells.finite(first), cells.finite(first + 1), cells.finite(first + 2));
  p.euler = EulerAngles{cells.finite(first + 3), cells.finite(first + 4), cells.finite(first + 5)};
  return p;
}

// The beam poses are listed scan by scan and beam by beam: row k is beam k mod N of the (k div N)-th
// scan (checked when every scan could be read: a skipped scan shifts the rows it would have named).
void check_beam_order(const BeamTruth& b, std::size_t k, const Dataset& data, RowCells& cells) {
  const auto n = static_cast<std::size_t>(data.manifest.laser.beam_count);
  if (n == 0 || k / n >= data.scans.size()) return;  // the count check below reports the surplus
  const int scan = data.scans[k / n].index, beam = static_cast<int>(k % n);
  if (b.scan != scan)
    cells.problem("scan", "must be " + std::to_string(scan) + " (one row per beam, scan by scan)");
  else if (b.beam != beam)
    cells.problem("beam", "must be " + std::to_string(beam) + " (one row per beam, in beam order)");
}

Truth truth_from(const Dataset& data, const RowReceivers& receivers, DatasetReport& report) {
  const fs::path& dir = data.directory;
  Truth truth;
  const bool other_rows_read = report.skipped_rows == 0;
  const LocatedJson extrinsics = read_located_json(dir / files::truth_extrinsics);
  truth.T_b_from_c = transform_from(JsonField::root_of(extrinsics)["T_b_from_c"]);
  truth.T_c_from_l = transform_from(JsonField::root_of(extrinsics)["T_c_from_l"]);
  const std::size_t expected_beams = data.scans.size() * static_cast<std::size_t>(data.manifest.laser.beam_count);
  std::size_t beam_rows = 0;
  TextTableReader beams(dir / files::truth_beams);
  if (header_is(beams, {"scan", "beam", "t_s", "north_m", "east_m", "down_m", "roll_rad", "pitch_rad", "yaw_rad", "true_range_m"},
                report)) {
    if (!receivers.beam_truth) truth.beams.reserve(expected_beams);
    for (TextRow row; beams.next_row(row);) {
      RowCells cells(beams, row, report);
      BeamTruth b{cells.integer(0), cells.integer(1), cells.finite(2), pose_from(cells, 3), cells.number(9)};
      if (cells.ok() && other_rows_read) check_beam_order(b, beam_rows, data, cells);
      if (!cells.ok()) {
        ++report.skipped_rows;
        continue;
      }
      ++beam_rows;
      if (receivers.beam_truth)
        receivers.beam_truth(data, truth, b);
      else
        truth.beams.push_back(b);
    }
  }
  TextTableReader exposures(dir / files::truth_exposures);
  if (header_is(exposures, {"frame", "t_s", "north_m", "east_m", "down_m", "roll_rad", "pitch_rad", "yaw_rad"}, report)) {
    for (TextRow row; exposures.next_row(row);) {
      RowCells cells(exposures, row, report);
      ExposureTruth e{cells.integer(0), cells.finite(1), pose_from(cells, 2)};
      const std::size_t k = truth.exposures.size();
      if (cells.ok() && other_rows_read && k < data.frames.size() && e.frame != data.frames[k].index) {
        cells.problem("frame", "must be " + std::to_string(data.frames[k].index) + ", the frame of camera/frames.csv's row " +
                                   std::to_string(k + 1) + " (one row per frame, in their order)");
      }
      if (cells.ok())
        truth.exposures.push_back(e);
      else
        ++report.skipped_rows;
    }
  }
  // The counts must match the other files when all their rows could be read (else they cannot).
  const bool all_rows_read = report.skipped_rows == 0;  // the truth's own rows too
  if (all_rows_read && beam_rows != expected_beams) {
    report.problems.push_back(file_error_message(
        beams.file(), 0, "", "holds " + std::to_string(beam_rows) + " beams, the scans " + std::to_string(expected_beams)));
  }
  if (all_rows_read && truth.exposures.size() != data.frames.size()) {
    report.problems.push_back(file_error_message(
        exposures.file(), 0, "",
        "holds " + std::to_string(truth.exposures.size()) + " exposures, camera/frames.csv " + std::to_string(data.frames.size())));
  }
  truth.scene_file = dir / files::truth_scene;
  read_located_json(truth.scene_file);
  return truth;
}

// Runs one part of the reading; a FileError stops that part only.
template <typename Part>
void guarded(DatasetReport& report, Part part) {
  try {
    part();
  } catch (const FileError& e) {
    report.problems.push_back(e.what());
  }
}

}  // namespace

NavigationRows::NavigationRows(const fs::path& directory, const Geodetic& origin, DatasetReport& report)
    : table_(directory / files::navigation), origin_(origin), report_(report) {
  const std::vector<std::string> header{"t_valid_s",  "t_publish_s", "lat_deg",         "lon_deg",          "h_m",           "v_north_m_s",
                                        "v_east_m_s", "v_down_m_s",  "a_north_m_s2",    "a_east_m_s2",      "a_down_m_s2",   "roll_rad",
                                        "pitch_rad",  "yaw_rad",     "roll_rate_rad_s", "pitch_rate_rad_s", "yaw_rate_rad_s"};
  header_ok_ = header_is(table_, header, report_);
}

bool NavigationRows::next(NavigationRecord& r) {
  if (!header_ok_) return false;
  for (TextRow row; table_.next_row(row);) {
    RowCells cells(table_, row, report_);
    double v[17] = {};
    for (std::size_t i = 0; i < 17; ++i) v[i] = cells.finite(i);
    if (cells.ok() && v[1] < v[0]) cells.problem("t_publish_s", "a solution cannot be published before it is valid");
    if (cells.ok() && last_t_valid_s_ && v[0] <= *last_t_valid_s_) {
      cells.problem("t_valid_s", "must increase from solution to solution");
    }
    if (cells.ok() && std::abs(v[2]) > 90.0) cells.problem("lat_deg", "must lie in [-90, 90]");
    if (cells.ok() && std::abs(v[3]) > 180.0) cells.problem("lon_deg", "must lie in [-180, 180]");
    // From the deepest sea floor to the edge of space: a height beyond puts o's coordinates out of any map.
    if (cells.ok() && (v[4] < -11000.0 || v[4] > 100000.0)) cells.problem("h_m", "must lie in [-11000, 100000] m");
    if (!cells.ok()) {
      ++report_.skipped_rows;
      continue;
    }
    r = NavigationRecord{};
    r.t_publish_s = v[1];
    r.position = Geodetic{v[2], v[3], v[4]};
    r.solution.t_nav_s = v[0];
    r.solution.t_o_b_m = ned_from_geodetic(origin_, r.position);
    r.solution.v_o_b_m_s = Vec3(v[5], v[6], v[7]);
    r.solution.a_o_b_m_s2 = Vec3(v[8], v[9], v[10]);
    r.solution.euler = EulerAngles{v[11], v[12], v[13]};
    r.solution.euler_rates = EulerRates{v[14], v[15], v[16]};
    last_t_valid_s_ = r.solution.t_nav_s;
    return true;
  }
  return false;
}

Manifest manifest_from_json_text(const std::string& text, const fs::path& source) {
  return manifest_from(parse_located_json(text, source));
}

Dataset read_dataset(const fs::path& directory, DatasetReport& report, const ReadOptions& options) {
  Dataset data;
  data.directory = directory;
  if (!fs::is_directory(directory)) {
    report.problems.push_back(directory.string() + ": is not a directory");
    return data;
  }
  bool manifest_ok = false;
  guarded(report, [&] {
    data.manifest = manifest_from(read_located_json(directory / files::manifest));
    manifest_ok = true;
  });
  if (!manifest_ok) return data;
  // The navigation comes before the scans (docs/dataset.md), so that its problems are listed first.
  guarded(report, [&] { data.navigation = navigation_from(data, options.receivers, report); });
  guarded(report, [&] { data.scans = scans_from(data, options.receivers, report); });
  guarded(report, [&] { data.frames = frames_from(directory, data.manifest.camera, options, report); });
  if (data.manifest.has_truth) guarded(report, [&] { data.truth = truth_from(data, options.receivers, report); });
  return data;
}

}  // namespace fovx::dataset
