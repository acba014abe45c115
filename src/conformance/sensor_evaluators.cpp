// Conformance evaluators for spec/2.3-sensors.md (EQ-2.20 is with the geometry). Input and output
// names are the spec's symbol names; each evaluator is a thin adapter over the sensor functions.

#include "fovx/conformance/registry.hpp"
#include "fovx/conformance/shared_inputs.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/sensors/beam_model.hpp"
#include "fovx/sensors/camera.hpp"
#include "fovx/sensors/camera_model.hpp"
#include "fovx/sensors/distortion.hpp"
#include "fovx/sensors/intensity.hpp"
#include "fovx/sensors/inverse_sensor_model.hpp"
#include "fovx/sensors/laser_beam.hpp"
#include "fovx/sensors/printed_forms.hpp"
#include "fovx/sensors/scan_geometry.hpp"
#include "fovx/sensors/time_of_flight.hpp"

namespace fovx::conformance {
namespace {

using nlohmann::json;

json eq_2_14(Inputs& in) {
  const double w0 = in.number("waist_radius_m"), lambda = in.number("wavelength_m");
  return json{{"beam_radius_m", beam_radius_gaussian_m(w0, lambda, in.number("range_m"))}};
}

json eq_2_15(Inputs& in) {
  const double gamma = in.number("divergence_full_angle_rad");
  return json{{"beam_diameter_m", beam_diameter_far_field_m(gamma, in.number("range_m"))}};
}

json far_field_range(Inputs& in) {
  const double w0 = in.number("waist_radius_m"), lambda = in.number("wavelength_m");
  const double tolerance = in.number("relative_tolerance");
  return json{{"divergence_full_angle_rad", divergence_full_angle_rad(w0, lambda)},
              {"far_field_range_m", far_field_range_m(w0, lambda, tolerance)}};
}

json eq_2_16(Inputs& in) {
  const double t_t = in.number("t_transmit_s");
  return json{{"time_of_flight_s", time_of_flight_s(t_t, in.number("t_detect_s"))}};
}

json eq_2_17(Inputs& in) { return json{{"range_m", range_from_time_of_flight_m(in.number("time_of_flight_s"))}}; }

json eq_2_18(Inputs& in) {
  IntensityInputs i;
  i.scale = in.number("scale");
  i.remission = in.number("remission");
  i.incidence_rad = in.number("incidence_rad");
  i.range_m = in.number("range_m");
  return json{{"intensity", received_intensity(i)}};
}

json eq_2_19(Inputs& in) {
  const double r = in.number("range_m"), polar = in.number("polar_rad");
  return json{{"p_m", to_json(point_from_spherical(r, polar, in.number("azimuth_rad")))}};
}

json line_scanner_point(Inputs& in) {
  const double r = in.number("range_m");
  return json{{"p_l_m", to_json(point_l_line_scanner(r, in.number("beam_angle_rad")))}};
}

json eq_2_21(Inputs& in) { return json{{"spot_area_m2", spot_area_m2(in.number("beam_diameter_m"))}}; }

json beam_model(Inputs& in) {
  BeamModel m;
  m.z_max_m = in.number("z_max_m");
  m.sigma_hit_m = in.number("sigma_hit_m");
  m.lambda_short_per_m = in.number("lambda_short_per_m");
  m.w_hit = in.number("w_hit");
  m.w_short = in.number("w_short");
  m.w_max = in.number("w_max");
  m.w_rand = in.number("w_rand");
  const double z_exp = in.number("z_exp_m"), z = in.number("z_m");
  return json{{"density_per_m", beam_model_density(m, z_exp, z)},
              {"cdf", beam_model_cdf(m, z_exp, z)},
              {"max_range_probability", beam_model_max_range_probability(m)}};
}

json eq_2_22(Inputs& in) {
  const double z = in.number("z_m"), z_p = in.number("z_p_m");
  return json{{"p", ideal_inverse_sensor_probability(z, z_p, in.number("z_max_m"))}};
}

json eq_2_23(Inputs& in) {
  const InverseSensorModel m = inverse_model_from(in);
  const double z = in.number("z_m");
  const std::optional<double> p = inverse_sensor_probability(m, z, in.number("z_p_m"));
  return p ? json{{"defined", true}, {"p", *p}} : json{{"defined", false}};
}

json eq_2_24(Inputs& in) {
  const InverseSensorModel m = inverse_model_from(in);
  const double z = in.number("z_m");
  return json{{"p_base", base_probability(m, z, in.number("z_p_m"))}};
}

json eq_2_25(Inputs& in) {
  const InverseSensorModel m = inverse_model_from(in);
  const double z = in.number("z_m");
  return json{{"p_obj", object_probability(m, z, in.number("z_p_m"))}};
}

json eq_2_26(Inputs& in) {
  const double sigma = in.number("sigma_m"), p_unknown = in.number("p_unknown");
  const double peak = in.number("peak_probability");
  return json{{"eta_max", max_admissible_eta(sigma, p_unknown)}, {"eta_for_peak", eta_for_peak_probability(peak, sigma, p_unknown)}};
}

json eq_2_28(Inputs& in) {
  const Mat34 P = in.matrix<3, 4>("P");
  const std::optional<Vec2> q = project_world_point(P, in.vec3("p_o"));
  return q ? json{{"visible", true}, {"q_px", to_json(*q)}} : json{{"visible", false}};
}

json eq_2_29(Inputs& in) {
  CameraIntrinsics i;
  i.camera_constant_m = in.number("camera_constant_m");
  i.pixel_pitch_x_m = in.number("pixel_pitch_x_m");
  i.pixel_pitch_y_m = in.number("pixel_pitch_y_m");
  i.axis_angle_rad = in.number("axis_angle_rad");
  i.x0_px = in.number("x0_px");
  i.y0_px = in.number("y0_px");
  return json{{"K", to_json(camera_matrix(i))}};
}

json eq_2_30(Inputs& in) {
  const Mat3 K = in.mat3("K");
  return json{{"P", to_json(projection_matrix(K, in.mat4("T_o_from_c")))}};
}

json eq_2_31(Inputs& in) {
  const Mat3 K = in.mat3("K");
  const std::optional<Vec2> q = project_camera_point(K, in.vec3("p_c"));
  return q ? json{{"visible", true}, {"q_px", to_json(*q)}} : json{{"visible", false}};
}

json pixel_ray(Inputs& in) {
  const Mat3 K = in.mat3("K");
  return json{{"ray_c", to_json(ray_c_from_pixel(K, in.vector<2>("q_px")))}};
}

json eq_2_32(Inputs& in) {
  const Vec2 q = in.vector<2>("q_px");
  return json{{"q_centred_px", to_json(centred_image_point(q, in.vector<2>("principal_point_px")))}};
}

json eq_2_33(Inputs& in) { return json{{"r_px", image_radius_px(in.vector<2>("q_centred_px"))}}; }

json eq_2_34(Inputs& in) {
  const Vec2 q = in.vector<2>("q_ideal_centred_px");
  return json{{"q_observed_centred_px", to_json(observed_centred_point(q, in.vector<2>("distortion_px")))}};
}

DistortionCoefficients radial_from(Inputs& in, DistortionCoefficients k = {}) {
  k.A1 = in.number("A1");
  k.A2 = in.number("A2");
  k.A3 = in.number("A3");
  k.r0_px = in.number("r0_px");
  return k;
}

DistortionCoefficients decentering_from(Inputs& in, DistortionCoefficients k = {}) {
  k.B1 = in.number("B1");
  k.B2 = in.number("B2");
  return k;
}

DistortionCoefficients affine_from(Inputs& in, DistortionCoefficients k = {}) {
  k.C1 = in.number("C1");
  k.C2 = in.number("C2");
  return k;
}

DistortionCoefficients coefficients_from(Inputs& in) { return affine_from(in, decentering_from(in, radial_from(in))); }

json eq_2_35(Inputs& in) {
  const DistortionCoefficients k = coefficients_from(in);
  return json{{"distortion_px", to_json(distortion_px(k, in.vector<2>("q_ideal_centred_px")))}};
}

json eq_2_36(Inputs& in) {
  const DistortionCoefficients k = radial_from(in);
  return json{{"radial_px", to_json(radial_distortion_px(k, in.vector<2>("q_centred_px")))}};
}

json eq_2_37(Inputs& in) {
  const DistortionCoefficients k = decentering_from(in);
  const Vec2 q = in.vector<2>("q_centred_px");
  return json{{"decentering_px", to_json(decentering_distortion_px(k, q))},
              {"decentering_printed_px", to_json(printed::decentering_distortion_eq_2_37(k, q))}};
}

json eq_2_38(Inputs& in) {
  const DistortionCoefficients k = affine_from(in);
  return json{{"affine_px", to_json(affine_distortion_px(k, in.vector<2>("q_centred_px")))}};
}

json distort_eval(Inputs& in) {
  const DistortionCoefficients k = coefficients_from(in);
  const Vec2 h = in.vector<2>("principal_point_px");
  return json{{"q_observed_px", to_json(distort(k, h, in.vector<2>("q_ideal_px")))}};
}

json undistort_eval(Inputs& in) {
  const DistortionCoefficients k = coefficients_from(in);
  const Vec2 h = in.vector<2>("principal_point_px");
  return json{{"q_ideal_px", to_json(undistort(k, h, in.vector<2>("q_observed_px")))}};
}

json opencv_distortion(Inputs& in) {
  OpenCvDistortion cv;
  cv.k1 = in.number("k1");
  cv.k2 = in.number("k2");
  cv.p1 = in.number("p1");
  cv.p2 = in.number("p2");
  cv.k3 = in.number("k3");
  const DistortionCoefficients k = distortion_from_opencv(cv, in.number("focal_length_px"));
  return json{{"A1", k.A1}, {"A2", k.A2}, {"A3", k.A3}, {"r0_px", k.r0_px}, {"B1", k.B1}, {"B2", k.B2}, {"C1", k.C1}, {"C2", k.C2}};
}

PyramidDownsampling downsampling_from(Inputs& in) {
  const std::string name = in.text("downsampling");
  if (name == "gaussian") return PyramidDownsampling::gaussian;
  if (name == "mean_of_four") return PyramidDownsampling::mean_of_four;
  throw InvalidArgument("downsampling", "must be \"gaussian\" or \"mean_of_four\", not \"" + name + "\"");
}

json camera_json(const Camera& c) {
  return json{{"width_px", c.width_px}, {"height_px", c.height_px}, {"fx_px", c.fx_px},
              {"fy_px", c.fy_px},       {"cx_px", c.cx_px},         {"cy_px", c.cy_px}};
}

json pyramid_camera(Inputs& in) {
  const Camera camera = camera_from(in);
  const int level = in.integer("level");
  const PyramidDownsampling downsampling = downsampling_from(in);
  json out = camera_json(camera_at_pyramid_level(camera, level, downsampling));
  out["q_full_px"] = to_json(full_resolution_pixel(in.vector<2>("q_level_px"), level, downsampling));
  return out;
}

json image_projection(Inputs& in) {
  const Camera camera = distorted_camera_from(in);
  const auto T_c_from_o = Transform<frame::c, frame::o>::from_matrix(in.mat4("T_c_from_o"), "T_c_from_o");
  const ImageProjection p = project_into_image(camera, T_c_from_o, in.vec3("p_o"));
  const char* status = p.status == ProjectionStatus::in_image        ? "in_image"
                       : p.status == ProjectionStatus::outside_image ? "outside_image"
                                                                     : "behind_camera";
  json out{{"status", status}, {"p_c", to_json(p.p_c)}};
  if (p.status != ProjectionStatus::behind_camera) {
    out["q_ideal_px"] = to_json(p.q_ideal_px);
    out["q_px"] = to_json(p.q_px);
  }
  return out;
}

}  // namespace

Camera camera_from(Inputs& in) {
  Camera c;
  c.width_px = in.integer("width_px");
  c.height_px = in.integer("height_px");
  c.fx_px = in.number("fx_px");
  c.fy_px = in.number("fy_px");
  c.cx_px = in.number("cx_px");
  c.cy_px = in.number("cy_px");
  return c;
}

Camera distorted_camera_from(Inputs& in) {
  Camera camera = camera_from(in);
  camera.distortion = OpenCvDistortion{in.number("k1"), in.number("k2"), in.number("p1"), in.number("p2"), in.number("k3")};
  require_valid_camera(camera, "camera");
  return camera;
}

InverseSensorModel inverse_model_from(Inputs& in) {
  InverseSensorModel m;
  m.p_free = in.number("p_free");
  m.p_unknown = in.number("p_unknown");
  m.sigma_m = in.number("sigma_m");
  m.eta = in.number("eta");
  m.z_max_m = in.number("z_max_m");
  return m;
}

std::vector<Evaluator> sensor_evaluators() {
  return {
      {"EQ-2.14", eq_2_14},
      {"EQ-2.15", eq_2_15},
      {"EQ-2.16", eq_2_16},
      {"EQ-2.17", eq_2_17},
      {"EQ-2.18", eq_2_18},
      {"EQ-2.19", eq_2_19},
      {"EQ-2.21", eq_2_21},
      {"EQ-2.22", eq_2_22},
      {"EQ-2.23", eq_2_23},
      {"EQ-2.24", eq_2_24},
      {"EQ-2.25", eq_2_25},
      {"EQ-2.26", eq_2_26},
      {"EQ-2.27", eq_2_23},
      {"EQ-2.28", eq_2_28},
      {"EQ-2.29", eq_2_29},
      {"EQ-2.30", eq_2_30},
      {"EQ-2.31", eq_2_31},
      {"EQ-2.32", eq_2_32},
      {"EQ-2.33", eq_2_33},
      {"EQ-2.34", eq_2_34},
      {"EQ-2.35", eq_2_35},
      {"EQ-2.36", eq_2_36},
      {"EQ-2.37", eq_2_37},
      {"EQ-2.38", eq_2_38},
      {"ALG-far-field-range", far_field_range},
      {"ALG-line-scanner-point", line_scanner_point},
      {"ALG-beam-model", beam_model},
      {"ALG-pixel-ray", pixel_ray},
      {"ALG-distort", distort_eval},
      {"ALG-undistort", undistort_eval},
      {"ALG-opencv-distortion", opencv_distortion},
      {"ALG-pyramid-camera", pyramid_camera},
      {"ALG-image-projection", image_projection},
  };
}

}  // namespace fovx::conformance
