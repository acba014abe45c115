// Conformance evaluators for spec/3.1-calibration.md.

#include "fovx/calibration/calibration_errors.hpp"
#include "fovx/calibration/extrinsic_solver.hpp"
#include "fovx/calibration/image_target.hpp"
#include "fovx/calibration/laser_target.hpp"
#include "fovx/calibration/leg_pairing.hpp"
#include "fovx/calibration/line_features.hpp"
#include "fovx/calibration/parameter_uncertainty.hpp"
#include "fovx/conformance/registry.hpp"

namespace fovx::conformance {
namespace {

using nlohmann::json;

std::vector<CalibrationView> views_from(Inputs& in) {
  std::vector<CalibrationView> views;
  for (Inputs& v : in.objects("views")) {
    views.push_back(CalibrationView{v.vector<2>("a"), v.vector<2>("b"), v.vector<2>("c"), v.vec3("E"), v.vec3("F")});
    v.finish();
  }
  return views;
}

json eq_3_1(Inputs& in) {
  const Vec2 a = in.vector<2>("a"), b = in.vector<2>("b"), e = in.vector<2>("e");
  return json{{"d_px", point_line_distance_px(a, b, e)}, {"signed_d_px", signed_point_line_distance_px(a, b, e)}};
}

json eq_3_2(Inputs& in) {
  const Mat3 K = in.mat3("K");
  const Mat4 T = in.mat4("T_c_from_l");
  const auto views = views_from(in);
  return json{{"cost_printed", calibration_cost_printed(views, K, T)}, {"residuals", to_json(calibration_residuals(views, K, T))}};
}

json eq_3_3(Inputs& in) {
  const Vec3 m0 = in.vec3("m0"), n = in.vec3("n"), u = in.vec3("u");
  return json{{"E", to_json(projection_onto_line(m0, n, u))}};
}

json regression_line_eval(Inputs& in) {
  const std::vector<double> flat = in.numbers("points");
  if (flat.size() % 3 != 0) throw ProtocolError("'points' must hold x, y, z triples");
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < flat.size(); i += 3) points.emplace_back(flat[i], flat[i + 1], flat[i + 2]);
  const Line3 line = regression_line(points);
  return json{{"m0", to_json(line.m0)}, {"n", to_json(line.n)}};
}

json solver_eval(Inputs& in) {
  const Mat3 K = in.mat3("K");
  const Mat4 initial = in.mat4("initial");
  const auto views = views_from(in);
  const CalibrationResult r = solve_extrinsics(views, K, initial);
  return json{{"T_c_from_l", to_json(r.T_c_from_l)}, {"cost", r.cost}};
}

json uncertainty_eval(Inputs& in) {
  const Mat3 K = in.mat3("K");
  const Mat4 T = in.mat4("T_c_from_l");
  const CalibrationUncertainty u = calibration_uncertainty(views_from(in), K, T);
  return json{{"sigma_rotation_vector_rad", to_json(u.sigma_rotation_vector_rad)}, {"sigma_translation_m", to_json(u.sigma_translation_m)}};
}

json laser_target_eval(Inputs& in) {
  TargetScan scan{in.numbers("ranges_m"), in.numbers("intensities"), in.number("first_beam_angle_rad"), in.number("angular_step_rad")};
  std::string why_not;
  const auto f = laser_target_features(scan, TargetSearch{}, why_not);
  if (!f) return json{{"found", false}, {"why_not", why_not}};
  return json{{"found", true}, {"r0", f->r0}, {"r1", f->r1}, {"d0", f->d0}, {"d1", f->d1}, {"E", to_json(f->E)}, {"F", to_json(f->F)}};
}

json image_corners_eval(Inputs& in) {
  const cv::Mat grey = in.grey_image("image");
  std::string why_not;
  const auto c = image_target_corners(grey, DistortionCoefficients{}, in.vector<2>("principal_point_px"), CornerSearch{}, why_not);
  if (!c) return json{{"found", false}, {"why_not", why_not}};
  return json{{"found", true}, {"a", to_json(c->a_px)}, {"b", to_json(c->b_px)}, {"c", to_json(c->c_px)}};
}

json leg_pairing_eval(Inputs& in) {
  const CalibrationView view{in.vector<2>("a"), in.vector<2>("b"), in.vector<2>("c"), in.vec3("E"), in.vec3("F")};
  const auto p = paired_legs(view, in.mat3("K"), in.mat4("T_c_from_l"));
  if (!p) return json{{"paired", false}};
  return json{{"paired", true},
              {"apex", p->apex},
              {"e_leg_end", p->e_leg_end},
              {"apex_margin_px", p->apex_margin_px},
              {"leg_margin_px", p->leg_margin_px},
              {"rms_px", p->rms_px},
              {"crossing_angle_deg", p->crossing_angle_deg}};
}

json calibration_errors_eval(Inputs& in) {
  const CalibrationErrors e = calibration_errors(in.mat4("estimate"), in.mat4("truth"));
  return json{{"eps_t_m", e.translation_m},
              {"eps_phi_deg", e.rotation_deg},
              {"translation_norm_m", e.translation_norm_m},
              {"rotation_angle_deg", e.rotation_angle_deg}};
}

}  // namespace

std::vector<Evaluator> calibration_evaluators() {
  return {
      {"EQ-3.1", eq_3_1},
      {"EQ-3.2", eq_3_2},
      {"EQ-3.3", eq_3_3},
      {"ALG-regression-line", regression_line_eval},
      {"ALG-calibration-solver", solver_eval},
      {"ALG-calibration-uncertainty", uncertainty_eval},
      {"ALG-target-laser-features", laser_target_eval},
      {"ALG-target-image-corners", image_corners_eval},
      {"ALG-leg-pairing", leg_pairing_eval},
      {"ALG-calibration-errors", calibration_errors_eval},
  };
}

}  // namespace fovx::conformance
