// Conformance evaluators for the cooperative fusion (spec/4.3-preprocessing.md, spec/4.4-cooperative-fusion.md).
// Input and output names are the spec's; each evaluator is a thin adapter over the fusion functions.

#include <algorithm>
#include <cmath>
#include <string>

#include "fovx/conformance/registry.hpp"
#include "fovx/conformance/shared_inputs.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/fusion/approximated_points.hpp"
#include "fovx/fusion/edge_pixels.hpp"
#include "fovx/fusion/fused_integration.hpp"
#include "fovx/fusion/laser_buffer.hpp"
#include "fovx/fusion/laser_distance.hpp"
#include "fovx/fusion/laser_trapezoid.hpp"
#include "fovx/fusion/line_subsets.hpp"
#include "fovx/fusion/plane_merging.hpp"
#include "fovx/fusion/polygon_backprojection.hpp"
#include "fovx/fusion/pseudo_measurements.hpp"
#include "fovx/fusion/segment_points.hpp"
#include "fovx/fusion/significance.hpp"
#include "fovx/fusion/trapezoids.hpp"
#include "fovx/geometry/motion_compensation.hpp"
#include "fovx/map/occupancy_map.hpp"

namespace fovx::conformance {
namespace {

using nlohmann::json;

std::vector<Vec2> points_from(Inputs& in, const std::string& name) {
  const std::vector<double> flat = in.numbers(name);
  if (flat.size() % 2 != 0) throw ProtocolError("'" + name + "' must hold u, v pairs");
  std::vector<Vec2> points;
  for (std::size_t i = 0; i < flat.size(); i += 2) points.emplace_back(flat[i], flat[i + 1]);
  return points;
}

json boundary_json(const std::vector<BoundaryPixel>& pixels) {
  json out = json::array();
  for (const BoundaryPixel& p : pixels) out.push_back(json{p.u, p.v, p.border});
  return out;
}

json edge_pixel_eval(Inputs& in) {
  const Vec2 q = in.vector<2>("q_px");
  const int width = in.integer("width_px"), height = in.integer("height_px");
  const auto pixel = edge_pixel(q, width, height);
  if (!pixel) return json{{"inside", false}};
  return json{{"inside", true}, {"pixel", json{pixel->u, pixel->v}}};
}

json search_axis_eval(Inputs& in) {
  const auto choice = search_axis(points_from(in, "tail_px"));
  if (!choice) return json{{"defined", false}};
  return json{{"defined", true}, {"axis", choice->axis == SearchAxis::columns ? "columns" : "rows"}, {"beta_rad", choice->beta_rad}};
}

json column_search_eval(Inputs& in) {
  const cv::Mat edges = in.grey_image("edges");
  std::vector<Pixel> seeds;
  for (const Vec2& s : points_from(in, "seeds")) {
    const std::string name = indexed("seeds", seeds.size());
    seeds.push_back(Pixel{whole_number(s.x(), name), whole_number(s.y(), name)});
  }
  const ColumnSearchResult r = column_search(edges, seeds);
  return json{{"U", boundary_json(r.U)}, {"D", boundary_json(r.D)}, {"seeds_on_edges", r.seeds_on_edges}};
}

// The answer holds up to one seed per column: a single number could ask for billions of them.
constexpr int kMaxSeedColumns = 65536;

json pseudo_measurements_eval(Inputs& in) {
  std::vector<TailPoint> tail;
  for (Inputs& point : in.objects("tail")) {
    tail.push_back(TailPoint{point.vector<2>("q_px"), point.number("range_m"), point.number("z_c_m")});
    point.finish();
  }
  const SpotProjection spot{in.number("divergence_full_angle_rad"), in.number("focal_length_px"), in.integer("width_px"),
                            in.integer("height_px")};
  if (spot.width_px > kMaxSeedColumns) {
    throw InvalidArgument("width_px", "is " + std::to_string(spot.width_px) + "; the conformance evaluates at most " +
                                          std::to_string(kMaxSeedColumns) + " columns");
  }
  json seeds = json::array();
  for (const Seed& s : column_seeds(tail, spot)) seeds.push_back(json{s.pixel.u, s.pixel.v, s.range_m, s.real});
  return json{{"seeds", seeds}};
}

std::vector<BoundaryPixel> boundary_from(Inputs& in, const std::string& name) {
  std::vector<BoundaryPixel> pixels;
  for (const Vec2& p : points_from(in, name)) {
    const std::string element = indexed(name, pixels.size());
    pixels.push_back(BoundaryPixel{whole_number(p.x(), element), whole_number(p.y(), element), false});
  }
  return pixels;
}

json eq_4_3(Inputs& in) {
  const std::vector<BoundaryPixel> pixels = boundary_from(in, "pixels");
  const LineSplit split = split_into_lines(pixels, in.number("max_distance_px"));
  json subsets = json::array();
  for (const LineSubset& s : split.subsets) subsets.push_back(json{s.pixels.front().u, s.pixels.back().u});
  return json{{"subsets", subsets}, {"singletons", split.singletons}};
}

// EQ-4.3 names its list 'pixels'; here it is U or D, and an error names which.
LineSplit split_named(const std::vector<BoundaryPixel>& pixels, double max_distance_px, const std::string& name) {
  try {
    return split_into_lines(pixels, max_distance_px);
  } catch (const InvalidArgument& e) {
    const std::string& argument = e.argument();
    if (argument.rfind("pixels", 0) != 0) throw;
    throw InvalidArgument(name + argument.substr(6), e.reason());
  }
}

json trapezoids_eval(Inputs& in) {
  const std::vector<BoundaryPixel> U = boundary_from(in, "U"), D = boundary_from(in, "D");
  const double d_max = in.number("max_distance_px");
  const TrapezoidSplit t = trapezoids_from(split_named(U, d_max, "U").subsets, split_named(D, d_max, "D").subsets);
  json trapezoids = json::array();
  for (const Trapezoid& z : t.trapezoids) {
    json corners = json::array();
    for (const Vec2& c : z.corners_px) corners.push_back(to_json(c));
    trapezoids.push_back(json{{"first_u", z.first_u}, {"last_u", z.last_u}, {"corners_px", corners}});
  }
  return json{{"trapezoids", trapezoids}, {"single_column", t.single_column}, {"crossed_legs", t.crossed_legs}};
}

// The library names a scan's end time scans[k].t_end_s and n_buf parameters.scans; the protocol's inputs
// are t_end_s[k] and scans (an unsorted t_end_s is t_end_s's error, not 'scans').
InvalidArgument named_as_laser_buffer_input(const InvalidArgument& e) {
  const std::string& name = e.argument();
  if (name == "parameters.scans") return InvalidArgument("scans", e.reason());
  const std::string prefix = "scans[", suffix = "].t_end_s";
  if (name.rfind(prefix, 0) == 0 && name.size() > prefix.size() + suffix.size() &&
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
    return InvalidArgument("t_end_s[" + name.substr(prefix.size(), name.size() - prefix.size() - suffix.size()) + "]", e.reason());
  }
  return e;
}

json laser_buffer_eval(Inputs& in) {
  std::vector<ScanRays> scans;
  for (const double t_end : in.numbers("t_end_s")) scans.push_back(ScanRays{static_cast<int>(scans.size()), {}, t_end});
  const double t_c = in.number("t_c_s");
  json buffered = json::array();
  try {
    for (const ScanRays* s : buffered_scans_at(scans, t_c, LaserBufferParameters{in.integer("scans")})) buffered.push_back(s->scan);
  } catch (const InvalidArgument& e) {
    throw named_as_laser_buffer_input(e);
  }
  return json{{"buffered", buffered}};
}

json eq_4_1(Inputs& in) {
  const NavigationHistory history = navigation_history_from(in);
  const auto T_b_from_l = Transform<frame::b, frame::l>::from_matrix(in.mat4("T_b_from_l"), "T_b_from_l");
  const double t_m = in.number("t_m_s");
  require_finite(t_m, "t_m_s");
  const Vec3 p_l = in.vec3("p_l_m");
  if (history.solution_for(t_m) == nullptr) return json{{"status", "before_navigation"}};
  return json{{"status", "placed"}, {"p_o_m", to_json(points_o_motion_compensated({{t_m, p_l}}, history, T_b_from_l).front())}};
}

const char* projection_status(ProjectionStatus status) {
  return status == ProjectionStatus::in_image ? "in_image" : status == ProjectionStatus::outside_image ? "outside_image" : "behind_camera";
}

json eq_4_2(Inputs& in) {
  const NavigationHistory history = navigation_history_from(in);
  const auto T_b_from_c = Transform<frame::b, frame::c>::from_matrix(in.mat4("T_b_from_c"), "T_b_from_c");
  const Camera camera = distorted_camera_from(in);
  const auto T_c_from_o = transform_c_from_o_at(history, T_b_from_c, in.number("t_c_s"));
  const ImageProjection p = project_into_image(camera, T_c_from_o, in.vec3("p_o_m"));
  json out{{"status", projection_status(p.status)}, {"p_c_m", to_json(p.p_c)}};
  if (p.status != ProjectionStatus::behind_camera) out["q_px"] = to_json(p.q_px);
  return out;
}

Line2 leg_from(Inputs& in, const std::string& name) {
  const Eigen::Vector4d two_points = in.vector<4>(name);
  const Vec2 a(two_points(0), two_points(1)), b(two_points(2), two_points(3));
  if (!(b.x() > a.x())) throw InvalidArgument(name, "must give two points of increasing u");
  // The difference of the halves cannot overflow, and Eigen's stable normalisation scales before it
  // squares; a u difference below 1e-308 of the v difference still vanishes in the direction.
  const Vec2 direction = (0.5 * b - 0.5 * a).stableNormalized();
  if (!(direction.x() > 0.0))
    throw InvalidArgument(name, "is vertical within double precision: its u difference vanishes against its v difference");
  return Line2{a, direction};
}

json segment_points_eval(Inputs& in) {
  std::vector<Trapezoid> trapezoids;
  for (Inputs& t : in.objects("trapezoids")) {
    const int first_u = t.integer("first_u"), last_u = t.integer("last_u");
    const Line2 upper = leg_from(t, "upper_px"), lower = leg_from(t, "lower_px");
    t.finish();
    trapezoids.push_back(trapezoid_over(first_u, last_u, upper, lower));
  }
  json members = json::array();
  for (const std::vector<int>& m : points_of_segments(trapezoids, points_from(in, "points_px"))) members.push_back(m);
  return json{{"members", members}};
}

std::vector<Vec3> points3_from(Inputs& in, const std::string& name) {
  const std::vector<double> flat = in.numbers(name);
  if (flat.size() % 3 != 0) throw ProtocolError("'" + name + "' must hold x, y, z triples");
  std::vector<Vec3> points;
  for (std::size_t i = 0; i < flat.size(); i += 3) points.emplace_back(flat[i], flat[i + 1], flat[i + 2]);
  return points;
}

json eq_4_4(Inputs& in) { return json{{"centroid_m", to_json(principal_components(points3_from(in, "points_m")).centroid)}}; }

json eq_4_5(Inputs& in) {
  const std::vector<Vec3> points = points3_from(in, "points_m");
  const Vec3 m = principal_components(points).centroid;
  json centred = json::array();
  for (const Vec3& p : points) centred.push_back(to_json(Vec3(p - m)));
  return json{{"centred_m", centred}};
}

json eq_4_6(Inputs& in) { return json{{"scatter_m2", to_json(principal_components(points3_from(in, "points_m")).scatter)}}; }

PlaneParameters plane_parameters_from(Inputs& in) { return PlaneParameters{in.integer("min_points"), in.number("spread_factor")}; }

json plane_conditions_eval(Inputs& in) {
  const PrincipalComponents<3> pca = principal_components(points3_from(in, "points_m"));
  const double sigma_l = in.number("sigma_l_m");
  const PlaneCondition c = plane_condition(pca, sigma_l, plane_parameters_from(in));
  return json{{"condition", c == PlaneCondition::defined ? "defined" : c == PlaneCondition::collinear ? "collinear" : "too_few_points"}};
}

json eq_4_7(Inputs& in) {
  const Plane plane = approximating_plane(principal_components(points3_from(in, "points_m")));
  return json{{"centroid_m", to_json(plane.centroid)}, {"normal", to_json(plane.normal)}};
}

json eq_4_8(Inputs& in) {
  const PrincipalComponents<3> pca = principal_components(points3_from(in, "points_m"));
  return json{{"variance_m2", plane_variance_m2(pca)}, {"printed_m2", printed::plane_variance_eq_4_8(pca)}};
}

json eq_4_9(Inputs& in) {
  const double variance = in.number("variance_m2");
  return json{{"sigma_e_m", approximation_sigma_m(variance, in.number("sigma_l_m"))}};
}

const char* corner_status(CornerStatus s) {
  switch (s) {
    case CornerStatus::valid: return "valid";
    case CornerStatus::behind: return "behind";
    case CornerStatus::grazing: return "grazing";
    case CornerStatus::far: return "far";
  }
  return "";
}

json polygon_backprojection_eval(Inputs& in) {
  const Camera camera = distorted_camera_from(in);
  Plane plane;
  plane.centroid = in.vec3("plane_centroid_m");
  plane.normal = in.vec3("plane_normal");
  const PolygonParameters parameters{in.number("grazing_angle_rad"), in.number("max_range_m")};
  const PolygonCorner c = backprojected_corner(camera, plane, in.vector<2>("q_edge_px"), parameters);
  json out{{"status", corner_status(c.status)}, {"q_ideal_px", to_json(c.q_ideal_px)}};
  if (c.status == CornerStatus::valid || c.status == CornerStatus::far) out["p_c_m"] = to_json(c.p_c);
  return out;
}

json plane_merging_eval(Inputs& in) {
  std::vector<std::vector<Vec3>> segments;
  for (Inputs& s : in.objects("segments")) {
    segments.push_back(points3_from(s, "points_m"));
    s.finish();
    // Named here, as the protocol spells it: the principal components know only 'points'.
    const std::string name = indexed("segments", segments.size() - 1) + ".points_m";
    for (std::size_t i = 0; i < segments.back().size(); ++i) require_finite(segments.back()[i], indexed(name, i));
  }
  const MergeParameters parameters{plane_parameters_from(in), in.number("sigma_l_m"), in.number("threshold_m2")};
  const MergeResult r = merged_planes(segments, parameters);
  return json{{"plane_of_segment", r.plane_of_segment}, {"merged", r.merged}, {"ambiguous", r.ambiguous}};
}

json eq_4_10(Inputs& in) {
  const InverseSensorModel laser = inverse_model_from(in);
  const double sigma_e = in.number("sigma_e_m"), eta = in.number("eta_point"), z_max_f = in.number("z_max_f_m");
  const InverseSensorModel point = approximated_point_model(laser, sigma_e, eta, z_max_f);
  const double z = in.number("z_m"), z_p = in.number("z_p_m");
  // The point's model bounds z by its z_max_m, which the protocol gives as z_max_f_m.
  require_in_range(z, 0.0, NamedBound{"z_max_f_m", z_max_f}, "z_m");
  return json{{"p_obj", object_probability(point, z, z_p)}, {"p", *inverse_sensor_probability(point, z, z_p)}};
}

json eq_4_11(Inputs& in) {
  const double eta_l = in.number("eta_l"), kl = in.number("kl_m");
  return json{{"eta_d", eta_by_distance(eta_l, kl, in.number("kp_m"))}};
}

json eq_4_12(Inputs& in) {
  const double b = in.number("b_m"), z_a = in.number("z_a_m");
  return json{{"a_m", intercept_size_m(b, z_a, in.number("z_b_m"))}};
}

json eq_4_13(Inputs& in) {
  const double f = in.number("f_px");
  return json{{"pixels_per_m", pixels_per_metre(f, in.number("z_m"))}};
}

json eq_4_14(Inputs& in) {
  const double eta_l = in.number("eta_l"), z = in.number("z_m");
  return json{{"eta_z", eta_by_range(eta_l, z, in.number("z_min_m"))}};
}

json laser_trapezoid_eval(Inputs& in) {
  const auto t = minimal_laser_trapezoid(points_from(in, "points_px"));
  if (!t) return json{{"defined", false}};
  return json{
      {"defined", true},
      {"u_min", t->u_min},
      {"u_max", t->u_max},
      {"upper_rows_px", json{leg_row_px(t->upper, t->u_min, "upper.direction"), leg_row_px(t->upper, t->u_max, "upper.direction")}},
      {"lower_rows_px", json{leg_row_px(t->lower, t->u_min, "lower.direction"), leg_row_px(t->lower, t->u_max, "lower.direction")}}};
}

// A tiny step asks for up to 40 001² directions, each tested against every polygon whose pixel box holds it
// and each a point of the answer: hours of work and gigabytes. A grid of 499² directions with one polygon,
// or 69² with a hundred, is what this bound still allows.
constexpr double kMaxGridWork = 5e5;

void require_small_grid(const Camera& camera, double step_rad, std::size_t polygons) {
  const double side = 2.0 * grid_index_bound(camera, step_rad) + 1.0;
  if (side * side * (1.0 + static_cast<double>(polygons)) > kMaxGridWork) {
    const std::string grid = number_text(side) + " × " + number_text(side) + " directions for " + std::to_string(polygons) +
                             (polygons == 1 ? " polygon" : " polygons");
    throw InvalidArgument("parameters.step_rad, polygons",
                          "make a grid of " + grid + "; the conformance evaluates at most 5·10^5 = side² × (1 + polygons)");
  }
}

json approximated_points_eval(Inputs& in) {
  Camera camera = camera_from(in);
  require_valid_camera(camera, "camera");
  std::vector<SurfacePolygon> polygons;
  for (Inputs& p : in.objects("polygons")) {
    SurfacePolygon polygon;
    polygon.plane.centroid = p.vec3("plane_centroid_m");
    polygon.plane.normal = p.vec3("plane_normal");
    const std::vector<Vec2> corners = points_from(p, "corners_ideal_px");
    p.finish();
    if (corners.size() != 4) throw ProtocolError("'corners_ideal_px' must hold four u, v pairs");
    for (std::size_t k = 0; k < 4; ++k) polygon.corners[k].q_ideal_px = corners[k];
    polygons.push_back(polygon);
  }
  const SamplingParameters parameters{in.number("step_rad"), PolygonParameters{in.number("grazing_angle_rad"), in.number("max_range_m")}};
  require_small_grid(camera, parameters.step_rad, polygons.size());
  const auto T_o_from_c = Transform<frame::o, frame::c>::from_matrix(in.mat4("T_o_from_c"), "T_o_from_c");
  const ApproximatedPoints a = approximated_points(polygons, camera, T_o_from_c, parameters);
  json indices = json::array(), ranges = json::array(), points_o = json::array();
  for (const ApproximatedPoint& p : a.points) {
    indices.push_back(p.polygon);
    ranges.push_back(p.range_m);
    points_o.push_back(to_json(p.p_o));
  }
  return json{{"polygon", indices},         {"range_m", ranges},    {"p_o_m", points_o}, {"directions", a.directions},
              {"no_polygon", a.no_polygon}, {"grazing", a.grazing}, {"far", a.far}};
}

SearchAxis axis_from(Inputs& in) {
  const std::string axis = in.text("axis");
  if (axis != "columns" && axis != "rows") throw InvalidArgument("axis", "must be \"columns\" or \"rows\", not \"" + axis + "\"");
  return axis == "columns" ? SearchAxis::columns : SearchAxis::rows;
}

json laser_distance_eval(Inputs& in) {
  const Camera camera = distorted_camera_from(in);
  require_valid_camera(camera, "camera");
  const SnapshotView view{camera, axis_from(in), PolygonParameters{in.number("grazing_angle_rad"), in.number("max_range_m")}};
  LaserTrapezoid t;
  t.u_min = in.number("u_min");
  t.u_max = in.number("u_max");
  t.upper = Line2{in.vector<2>("upper_point_px"), in.vector<2>("upper_direction")};
  t.lower = Line2{in.vector<2>("lower_point_px"), in.vector<2>("lower_direction")};
  Plane plane;
  plane.centroid = in.vec3("plane_centroid_m");
  plane.normal = in.vec3("plane_normal");
  const auto d = laser_distance_on_plane(t, plane, in.vec3("p_c_m"), view);
  if (!d) return json{{"defined", false}};
  return json{{"defined", true}, {"kl_m", d->kl_m}, {"kp_m", d->kp_m}, {"k_c_m", to_json(d->k_c)}, {"l_c_m", to_json(d->l_c)}};
}

json fused_integration_eval(Inputs& in) {
  const std::vector<double> scans = in.numbers("scan_end_times_s"), exposures = in.numbers("exposure_times_s");
  json kinds = json::array(), indices = json::array();
  for (const FusionEvent& e : fusion_events(scans, exposures)) {
    kinds.push_back(e.kind == FusionEventKind::scan ? "scan" : "exposure");
    indices.push_back(e.index);
  }
  return json{{"kinds", kinds}, {"indices", indices}};
}

// Rays of one model: `origin` and `end` of each object of the array.
std::vector<PointRay> point_rays_from(Inputs& in, const std::string& name, const InverseSensorModel& model) {
  std::vector<PointRay> rays;
  for (Inputs& ray : in.objects(name)) {
    const Vec3 origin = ray.vec3("origin"), end = ray.vec3("end");
    require_finite(origin, "origin");
    require_finite(end, "end");
    rays.push_back(PointRay{origin, end, model, model.eta, model.eta});
    ray.finish();
  }
  return rays;
}

// The map after the rays of `before`, one Bayes update each, and then one snapshot of `rays` weighed as
// `weight` says; plain rule, no clamping.
json snapshot_cell_update_eval(Inputs& in) {
  const InverseSensorModel model = inverse_model_from(in);
  const std::string weight = in.text("weight");
  if (weight != "point" && weight != "cell") throw InvalidArgument("weight", "must be \"point\" or \"cell\", not \"" + weight + "\"");
  OccupancyMap map(in.number("resolution_m"), /*clamping=*/false, model.p_unknown);
  FusionModelParameters parameters;
  parameters.point_rule = FreeMarkingRule::plain();
  integrate_point_rays(map, point_rays_from(in, "before", model), parameters.point_rule);
  parameters.weight = weight == "cell" ? SnapshotWeight::per_cell : SnapshotWeight::per_point;
  const long long outside = integrate_snapshot_rays(map, point_rays_from(in, "rays", model), parameters);
  return json{{"outside_tree", outside}, {"cells", queried_cells(in, map.tree())}};
}

json fused_significance_eval(Inputs& in) {
  const double eta_l = in.number("eta_l"), eta_d = in.number("eta_d"), eta_z = in.number("eta_z");
  const std::string combination = in.text("combination");
  if (combination != "product" && combination != "minimum")
    throw InvalidArgument("combination", "must be \"product\" or \"minimum\", not \"" + combination + "\"");
  return json{{"eta", fused_significance(eta_l, eta_d, eta_z,
                                         combination == "product" ? SignificanceCombination::product : SignificanceCombination::minimum)}};
}

}  // namespace

std::vector<Evaluator> fusion_evaluators() {
  return {
      {"ALG-edge-pixel", edge_pixel_eval},
      {"ALG-search-axis", search_axis_eval},
      {"ALG-column-search", column_search_eval},
      {"ALG-pseudo-measurements", pseudo_measurements_eval},
      {"EQ-4.3", eq_4_3},
      {"ALG-trapezoids", trapezoids_eval},
      {"ALG-laser-buffer", laser_buffer_eval},
      {"EQ-4.1", eq_4_1},
      {"EQ-4.2", eq_4_2},
      {"ALG-segment-points", segment_points_eval},
      {"EQ-4.4", eq_4_4},
      {"EQ-4.5", eq_4_5},
      {"EQ-4.6", eq_4_6},
      {"ALG-plane-conditions", plane_conditions_eval},
      {"EQ-4.7", eq_4_7},
      {"EQ-4.8", eq_4_8},
      {"EQ-4.9", eq_4_9},
      {"ALG-polygon-backprojection", polygon_backprojection_eval},
      {"ALG-plane-merging", plane_merging_eval},
      {"EQ-4.10", eq_4_10},
      {"EQ-4.11", eq_4_11},
      {"EQ-4.12", eq_4_12},
      {"EQ-4.13", eq_4_13},
      {"EQ-4.14", eq_4_14},
      {"ALG-fused-significance", fused_significance_eval},
      {"ALG-laser-trapezoid", laser_trapezoid_eval},
      {"ALG-approximated-points", approximated_points_eval},
      {"ALG-laser-distance", laser_distance_eval},
      {"ALG-fused-integration", fused_integration_eval},
      {"ALG-snapshot-cell-update", snapshot_cell_update_eval},
  };
}

}  // namespace fovx::conformance
