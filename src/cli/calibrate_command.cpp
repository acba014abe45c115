#include "fovx/cli/calibrate_command.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <opencv2/imgproc.hpp>
#include <ostream>

#include "fovx/calibration/calibration_errors.hpp"
#include "fovx/cli/calibration_formats.hpp"
#include "fovx/cli/output_files.hpp"
#include "fovx/core/atomic_file.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/result_directory.hpp"
#include "fovx/dataset/dataset_reader.hpp"
#include "fovx/dataset/dataset_writer.hpp"
#include "fovx/dataset/frame_image.hpp"
#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/pipeline/dataset_calibration.hpp"
#include "fovx/sensors/camera_model.hpp"
#include "fovx/sensors/distortion.hpp"

namespace fovx::cli {
namespace {

namespace fs = std::filesystem;

// The frame with the found corners and legs (green), and E, F projected with the solution (red), all
// distorted back into the recorded image.
void write_overlay(const cv::Mat& grey, const CalibrationPair& pair, const dataset::Manifest& m, const Mat4& T_c_from_l,
                   const fs::path& file) {
  cv::Mat colour;
  cv::cvtColor(grey, colour, cv::COLOR_GRAY2BGR);
  const DistortionCoefficients k = m.camera.distortion_px();
  const Vec2 principal = m.camera.principal_point_px();
  // The corners were found undistorted; the overlay draws them where the recorded image shows them.
  const auto image_point = [&](const Vec2& ideal) {
    const Vec2 q = distort(k, principal, ideal);
    return cv::Point2d(q.x(), q.y());
  };
  const auto T = Transform<frame::c, frame::l>::from_matrix(T_c_from_l, "T_c_from_l");
  const auto& v = *pair.view;
  for (const Vec2* c : {&v.a_px, &v.b_px, &v.c_px}) cv::circle(colour, image_point(*c), 4, cv::Scalar(0, 200, 0), 1, cv::LINE_AA);
  for (const Vec2* c : {&v.b_px, &v.c_px}) {
    cv::line(colour, image_point(v.a_px), image_point(*c), cv::Scalar(0, 200, 0), 1, cv::LINE_AA);
  }
  for (const Vec3* p : {&v.E_l_m, &v.F_l_m}) {
    const ImageProjection seen = project_into_image(m.camera, T, *p);
    if (seen.status == ProjectionStatus::behind_camera) continue;
    cv::circle(colour, cv::Point2d(seen.q_px.x(), seen.q_px.y()), 3, cv::Scalar(0, 0, 255), cv::FILLED, cv::LINE_AA);
  }
  write_png(file, colour);
}

// The overlays are one result, written whole (docs/outputs.md).
ResultDirectoryKind overlays_kind() { return marked_result_kind("fovx calibrate --overlays"); }

}  // namespace

int run_calibrate(const CalibrateRequest& request, std::ostream& out, std::ostream& err) {
  const fs::path json_file =
      request.output_json.empty() ? fs::path(request.dataset_dir) / "calibration.json" : fs::path(request.output_json);
  const fs::path yaml_file = fs::path(json_file).replace_extension(".yaml");
  check_output_paths({json_file, yaml_file});
  if (!request.overlays_dir.empty()) check_result_directory(request.overlays_dir, overlays_kind());
  const dataset::Dataset data = consumed_dataset(request.dataset_dir, "fovx calibrate", request.damaged_rows, err);
  if (data.scans.empty() || data.frames.empty()) {
    err << "fovx calibrate: " << request.dataset_dir << ": needs laser scans and camera frames\n";
    return 2;
  }
  std::vector<cv::Mat> images;
  for (const auto& frame : data.frames) images.push_back(dataset::read_frame_image(frame.image, data.manifest.camera));
  DatasetCalibrationOptions options;
  if (request.ef_rule == "beam-on-line")
    options.laser.ef_rule = EfRule::beam_on_line;
  else if (request.ef_rule != "projection")
    throw InvalidArgument("ef", "must be projection or beam-on-line, not '" + request.ef_rule + "'");
  const DatasetCalibration calibration = calibrate_dataset(data, images, options);
  int used = 0, relabelled = 0;
  for (const auto& pair : calibration.pairs) {
    out << "  scan " << pair.scan << " / frame " << pair.frame << ": ";
    if (pair.view) {
      out << "target found in both";
    } else {
      out << "skipped, " << pair.why_not;
    }
    if (!pair.legs_relabelled.empty()) out << " (legs paired by the data: " << pair.legs_relabelled << ")";
    out << "\n";
    used += pair.view ? 1 : 0;
    relabelled += pair.legs_relabelled.empty() ? 0 : 1;
  }
  out << used << " of " << calibration.pairs.size() << " pairs used; " << relabelled
      << " relabelled against the upright guess; legs paired and solved in " << calibration.rounds
      << (calibration.rounds == 1 ? " round" : " rounds") << (calibration.pairing_stable ? "" : " — WARNING: the pairing did not settle")
      << "\n";
  if (!calibration.result) {
    err << "fovx calibrate: " << calibration.why_not << "\n";
    return 1;
  }
  const CalibrationResult& r = *calibration.result;
  out << std::fixed << std::setprecision(4) << "T_c_from_l: translation (" << r.T_c_from_l(0, 3) << ", " << r.T_c_from_l(1, 3) << ", "
      << r.T_c_from_l(2, 3) << ") m; residual RMS " << r.rms_residual_px << " px after " << r.iterations << " iterations"
      << (r.likely_local_minimum ? " — WARNING: likely a local minimum" : "") << "\n";
  nlohmann::ordered_json result{{"T_c_from_l", dataset::transform_json(r.T_c_from_l)},
                                {"views", used},
                                {"cost_px2", r.cost},
                                {"rms_residual_px", r.rms_residual_px},
                                {"likely_local_minimum", r.likely_local_minimum},
                                {"legs_relabelled", relabelled},
                                {"pairing_rounds", calibration.rounds},
                                {"pairing_stable", calibration.pairing_stable}};
  // Absent means eq. 3.3 as printed, so that results of the default stay as they always were.
  if (options.laser.ef_rule == EfRule::beam_on_line) result["ef_rule"] = "beam_on_line";
  if (data.truth) {
    const Mat4& truth = data.truth->T_c_from_l;
    const CalibrationErrors found = calibration_errors(r.T_c_from_l, truth);
    const CalibrationErrors nominal = calibration_errors(data.manifest.T_c_from_l, truth);
    out << "against the truth: " << found.translation_norm_m << " m and " << found.rotation_angle_deg
        << " deg off (the nominal mounting: " << nominal.translation_norm_m << " m and " << nominal.rotation_angle_deg
        << " deg); as §3.1.5 measures it: eps_t " << found.translation_m << " m, eps_phi " << found.rotation_deg << " deg\n";
    result["error_against_truth"] = {{"translation_m", found.translation_norm_m},
                                     {"rotation_deg", found.rotation_angle_deg},
                                     {"eps_t_m", found.translation_m},
                                     {"eps_phi_deg", found.rotation_deg}};
  }
  out.unsetf(std::ios::floatfield);
  std::vector<CalibrationView> views;
  for (const auto& pair : calibration.pairs) {
    if (pair.view) views.push_back(*pair.view);
  }
  const CalibrationReport report{r.T_c_from_l, calibration_uncertainty(views, data.manifest.camera.camera_matrix(), r.T_c_from_l),
                                 r.rms_residual_px, used};
  result.update(calibration_forms_json(report));
  const auto& sigma = report.uncertainty;
  out << std::setprecision(3) << "standard deviations: rotation vector (" << sigma.sigma_rotation_vector_rad.transpose() * 180 / M_PI
      << ") deg, translation (" << sigma.sigma_translation_m.transpose() << ") m\n";
  out.unsetf(std::ios::floatfield);
  out << "ROS: " << result["ros"]["static_transform_publisher"].get<std::string>() << "\n";
  write_json(json_file, result);
  write_file_atomically(yaml_file, calibration_yaml(report));
  out << "wrote " << json_file.string() << " and " << yaml_file.string() << " (cv::FileStorage)\n";
  if (!request.overlays_dir.empty()) {
    write_result_directory(request.overlays_dir, overlays_kind(), [&](const fs::path& dir) {
      for (const auto& pair : calibration.pairs) {
        if (!pair.view) continue;
        write_overlay(images[static_cast<std::size_t>(pair.frame)], pair, data.manifest, r.T_c_from_l,
                      dir / ("view_" + std::to_string(pair.scan) + ".png"));
      }
    });
    out << "wrote the overlays into " << request.overlays_dir << "\n";
  }
  return 0;
}

}  // namespace fovx::cli
