// Conformance evaluators for spec/2.2-frames.md and EQ-2.20. Input and output names are the spec's
// symbol names; each evaluator is a thin adapter over the pure geometry functions.

#include "fovx/conformance/registry.hpp"
#include "fovx/conformance/shared_inputs.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/geometry/local_frame.hpp"
#include "fovx/geometry/motion_compensation.hpp"
#include "fovx/geometry/navigation_history.hpp"
#include "fovx/geometry/pose_extrapolation.hpp"
#include "fovx/geometry/principal_components.hpp"
#include "fovx/geometry/printed_forms.hpp"
#include "fovx/geometry/rigid_transform.hpp"
#include "fovx/geometry/rotation.hpp"

namespace fovx::conformance {

EulerAngles euler_from(Inputs& in) { return EulerAngles{in.number("phi_rad"), in.number("theta_rad"), in.number("psi_rad")}; }

NavigationSolution navigation_from(Inputs& in) {
  NavigationSolution nav;
  nav.t_nav_s = in.number("t_nav_s");
  nav.t_o_b_m = in.vec3("t_o_b_m");
  nav.v_o_b_m_s = in.vec3("v_o_b_m_s");
  nav.a_o_b_m_s2 = in.vec3("a_o_b_m_s2");
  nav.euler = euler_from(in);
  nav.euler_rates = EulerRates{in.number("phi_rate_rad_s"), in.number("theta_rate_rad_s"), in.number("psi_rate_rad_s")};
  return nav;
}

NavigationHistory navigation_history_from(Inputs& in) {
  std::vector<NavigationSolution> solutions;
  for (Inputs& nav : in.objects("navigation")) {
    solutions.push_back(navigation_from(nav));
    nav.finish();
  }
  return NavigationHistory(std::move(solutions));
}

namespace {

using nlohmann::json;

json euler_json(const EulerAngles& e) { return json{{"phi_rad", e.phi_rad}, {"theta_rad", e.theta_rad}, {"psi_rad", e.psi_rad}}; }

Geodetic origin_from(Inputs& in) { return Geodetic{in.number("lat0_deg"), in.number("lon0_deg"), in.number("h0_m")}; }
Geodetic point_from(Inputs& in) { return Geodetic{in.number("lat_deg"), in.number("lon_deg"), in.number("h_m")}; }

json eq_2_1(Inputs& in) {
  const Mat3 R = in.mat3("R_b_from_s");
  const Vec3 t = in.vec3("t_b_s"), p_b = in.vec3("p_b");
  return json{{"p_s", to_json(point_s_from_b(R, t, p_b))}, {"p_s_printed", to_json(printed::point_s_eq_2_1(R, t, p_b))}};
}

json eq_2_2(Inputs& in) {
  const Mat3 R = in.mat3("R_b_from_s");
  const Vec3 t = in.vec3("t_b_s");
  return json{{"p_b", to_json(point_b_from_s(R, t, in.vec3("p_s")))}};
}

json eq_2_3(Inputs& in) {
  const EulerAngles e = euler_from(in);
  return json{{"R_x", to_json(rotation_x(e.phi_rad))},
              {"R_y", to_json(rotation_y(e.theta_rad))},
              {"R_z", to_json(rotation_z(e.psi_rad))},
              {"R_x_printed", to_json(printed::rotation_x_eq_2_3(e.phi_rad))},
              {"R_y_printed", to_json(printed::rotation_y_eq_2_3(e.theta_rad))},
              {"R_z_printed", to_json(printed::rotation_z_eq_2_3(e.psi_rad))}};
}

json eq_2_4(Inputs& in) {
  const EulerAngles e = euler_from(in);
  return json{{"R_b_from_s", to_json(rotation_b_from_s(e))}, {"R_printed", to_json(printed::rotation_eq_2_4(e))}};
}

json euler_from_rotation_eval(Inputs& in) {
  const EulerDecomposition d = euler_from_rotation(in.mat3("R_b_from_s"));
  json out = euler_json(d.euler);
  out["gimbal_lock"] = d.gimbal_lock;
  return out;
}

json eq_2_5(Inputs& in) {
  const Mat3 R = in.mat3("R_b_from_s");
  return json{{"T_b_from_s", to_json(homogeneous_transform(R, in.vec3("t_b_s")))}};
}

json eq_2_6(Inputs& in) { return json{{"T_b_from_a", to_json(inverse_transform(in.mat4("T_a_from_b")))}}; }

json eq_2_7(Inputs& in) {
  const Mat4 T = in.mat4("T_a_from_b");
  return json{{"p_a", to_json(transform_point(T, in.vec3("p_b")))}};
}

json eq_2_8(Inputs& in) {
  const Mat4 T_o_from_b = in.mat4("T_o_from_b");
  return json{{"T_o_from_c", to_json(transform_o_from_c(T_o_from_b, in.mat4("T_b_from_c")))}};
}

json eq_2_9(Inputs& in) {
  const Mat4 T_o_from_b = in.mat4("T_o_from_b");
  return json{{"T_c_from_o", to_json(transform_c_from_o(T_o_from_b, in.mat4("T_b_from_c")))}};
}

json eq_2_10(Inputs& in) {
  const Mat4 T_o_from_c = in.mat4("T_o_from_c");
  return json{{"p_o", to_json(point_o_from_c(T_o_from_c, in.vec3("p_c")))}};
}

json eq_2_11(Inputs& in) {
  const Mat4 T_b_from_c = in.mat4("T_b_from_c"), T_c_from_l = in.mat4("T_c_from_l");
  return json{{"T_b_from_l", to_json(transform_b_from_l(T_b_from_c, T_c_from_l))},
              {"T_printed", to_json(printed::transform_eq_2_11(T_c_from_l, T_b_from_c))}};
}

json eq_2_12(Inputs& in) {
  const Mat4 T_o_from_b = in.mat4("T_o_from_b"), T_b_from_l = in.mat4("T_b_from_l");
  const Vec3 p_l = in.vec3("p_l");
  return json{{"p_o", to_json(point_o_from_l(T_o_from_b, T_b_from_l, p_l))}, {"T_o_from_l", to_json(compose(T_o_from_b, T_b_from_l))}};
}

json eq_2_13(Inputs& in) {
  const NavigationSolution nav = navigation_from(in);
  const PoseAtTime pose = pose_extrapolated(nav, in.number("t_s"));
  json out = euler_json(pose.euler);
  out["t_o_b_m"] = to_json(pose.t_o_b_m);
  return out;
}

json attitude_body_rates(Inputs& in) {
  const EulerAngles e = euler_from(in);
  const Vec3 omega = in.vec3("omega_b_rad_s");
  const double dt = in.number("dt_s");
  const EulerRates rates = euler_rates_from_body_rates(e, omega);
  return json{{"R_o_from_b", to_json(attitude_extrapolated_body_rates(rotation_b_from_s(e), omega, dt))},
              {"phi_rate_rad_s", rates.phi_rad_s},
              {"theta_rate_rad_s", rates.theta_rad_s},
              {"psi_rate_rad_s", rates.psi_rad_s}};
}

json eq_2_20(Inputs& in) {
  LaserPlatform platform;
  for (Inputs& nav : in.objects("navigation")) {
    platform.navigation.push_back(navigation_from(nav));
    nav.finish();
  }
  platform.T_b_from_l = in.mat4("T_b_from_l");
  std::vector<TimedLaserPoint> points;
  for (Inputs& point : in.objects("points")) {
    points.push_back(TimedLaserPoint{point.number("t_s"), point.vec3("p_l_m")});
    point.finish();
  }
  json points_o = json::array();
  for (const Vec3& p : points_o_motion_compensated(points, platform)) points_o.push_back(to_json(p));
  return json{{"points_o_m", points_o}};
}

NavigationChoice choice_from(Inputs& in) {
  const std::string choice = in.text("choice");
  if (choice == "valid_at") return NavigationChoice::valid_at;
  if (choice == "published_by") return NavigationChoice::published_by;
  throw InvalidArgument("choice", "must be \"valid_at\" or \"published_by\", not \"" + choice + "\"");
}

json sensor_pose_at_time(Inputs& in) {
  std::vector<NavigationSolution> solutions;
  std::vector<double> t_publish_s;
  for (Inputs& nav : in.objects("navigation")) {
    solutions.push_back(navigation_from(nav));
    t_publish_s.push_back(nav.number("t_publish_s"));
    nav.finish();
  }
  const NavigationHistory history(std::move(solutions), std::move(t_publish_s));
  const auto T_b_from_s = Transform<frame::b, frame::c>::from_matrix(in.mat4("T_b_from_s"), "T_b_from_s");
  const double t_s = in.number("t_s");
  return json{{"T_o_from_s", to_json(transform_o_from_sensor_at(history, T_b_from_s, t_s, choice_from(in)).matrix())}};
}

json principal_components_eval(Inputs& in) {
  const std::vector<double> flat = in.numbers("points");
  if (flat.size() % 3 != 0) throw ProtocolError("'points' must hold x, y, z triples");
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < flat.size(); i += 3) points.emplace_back(flat[i], flat[i + 1], flat[i + 2]);
  const PrincipalComponents<3> pca = principal_components(points);
  json projectors = json::array();
  for (int i = 0; i < 3; ++i) {
    const Vec3 v = pca.eigenvectors.col(i);
    projectors.push_back(to_json(Mat3(v * v.transpose())));
  }
  return json{{"centroid", to_json(pca.centroid)},
              {"scatter", to_json(pca.scatter)},
              {"eigenvalues", to_json(pca.eigenvalues)},
              {"axis_projectors", projectors},
              {"condition_ratio", pca.condition_ratio}};
}

json ned_from_geodetic_eval(Inputs& in) {
  const Geodetic origin = origin_from(in);
  return json{{"ned_m", to_json(ned_from_geodetic(origin, point_from(in)))}};
}

json geodetic_from_ned_eval(Inputs& in) {
  const Geodetic origin = origin_from(in);
  const Geodetic p = geodetic_from_ned(origin, in.vec3("ned_m"));
  return json{{"lat_deg", p.lat_deg}, {"lon_deg", p.lon_deg}, {"h_m", p.h_m}};
}

json ned_flat_earth_eval(Inputs& in) {
  const Geodetic origin = origin_from(in);
  return json{{"ned_m", to_json(ned_from_geodetic_flat_earth(origin, point_from(in)))}};
}

}  // namespace

std::vector<Evaluator> geometry_evaluators() {
  return {
      {"EQ-2.1", eq_2_1},
      {"EQ-2.2", eq_2_2},
      {"EQ-2.3", eq_2_3},
      {"EQ-2.4", eq_2_4},
      {"EQ-2.5", eq_2_5},
      {"EQ-2.6", eq_2_6},
      {"EQ-2.7", eq_2_7},
      {"EQ-2.8", eq_2_8},
      {"EQ-2.9", eq_2_9},
      {"EQ-2.10", eq_2_10},
      {"EQ-2.11", eq_2_11},
      {"EQ-2.12", eq_2_12},
      {"EQ-2.13", eq_2_13},
      {"EQ-2.20", eq_2_20},
      {"ALG-euler-from-rotation", euler_from_rotation_eval},
      {"ALG-attitude-body-rates", attitude_body_rates},
      {"ALG-ned-from-geodetic", ned_from_geodetic_eval},
      {"ALG-geodetic-from-ned", geodetic_from_ned_eval},
      {"ALG-ned-flat-earth", ned_flat_earth_eval},
      {"ALG-sensor-pose-at-time", sensor_pose_at_time},
      {"ALG-principal-components", principal_components_eval},
  };
}

}  // namespace fovx::conformance
