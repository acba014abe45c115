// Conformance evaluators for the cooperative fusion (spec/4.3-preprocessing.md, spec/4.4-cooperative-fusion.md).
// Input and output names are the spec's; each evaluator is a thin adapter over the fusion functions.

#include <cmath>

#include "conformance/registry.hpp"
#include "core/invalid_argument.hpp"
#include "fusion/edge_pixels.hpp"
#include "fusion/line_subsets.hpp"
#include "fusion/pseudo_measurements.hpp"
#include "fusion/trapezoids.hpp"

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
  return json{{"defined", true},
              {"axis", choice->axis == SearchAxis::columns ? "columns" : "rows"},
              {"beta_rad", choice->beta_rad}};
}

json column_search_eval(Inputs& in) {
  const cv::Mat values = in.image("edges");
  cv::Mat edges;
  values.convertTo(edges, CV_8U);
  std::vector<Pixel> seeds;
  for (const Vec2& s : points_from(in, "seeds")) {
    if (s.x() != std::floor(s.x()) || s.y() != std::floor(s.y())) throw InvalidArgument("seeds", "must be whole pixels");
    seeds.push_back(Pixel{static_cast<int>(s.x()), static_cast<int>(s.y())});
  }
  const ColumnSearchResult r = column_search(edges, seeds);
  return json{{"U", boundary_json(r.U)}, {"D", boundary_json(r.D)}, {"seeds_on_edges", r.seeds_on_edges}};
}

json pseudo_measurements_eval(Inputs& in) {
  std::vector<TailPoint> tail;
  for (Inputs& point : in.objects("tail")) {
    tail.push_back(TailPoint{point.vector<2>("q_px"), point.number("range_m"), point.number("z_c_m")});
    point.finish();
  }
  const SpotProjection spot{in.number("divergence_full_angle_rad"), in.number("focal_length_px"), in.integer("width_px"),
                            in.integer("height_px")};
  json seeds = json::array();
  for (const Seed& s : column_seeds(tail, spot)) seeds.push_back(json{s.pixel.u, s.pixel.v, s.range_m, s.real});
  return json{{"seeds", seeds}};
}

std::vector<BoundaryPixel> boundary_from(Inputs& in, const std::string& name) {
  std::vector<BoundaryPixel> pixels;
  for (const Vec2& p : points_from(in, name)) {
    if (p.x() != std::floor(p.x()) || p.y() != std::floor(p.y())) throw InvalidArgument(name, "must be whole pixels");
    pixels.push_back(BoundaryPixel{static_cast<int>(p.x()), static_cast<int>(p.y()), false});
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

json trapezoids_eval(Inputs& in) {
  const std::vector<BoundaryPixel> U = boundary_from(in, "U"), D = boundary_from(in, "D");
  const double d_max = in.number("max_distance_px");
  const TrapezoidSplit t = trapezoids_from(split_into_lines(U, d_max).subsets, split_into_lines(D, d_max).subsets);
  json trapezoids = json::array();
  for (const Trapezoid& z : t.trapezoids) {
    json corners = json::array();
    for (const Vec2& c : z.corners_px) corners.push_back(to_json(c));
    trapezoids.push_back(json{{"first_u", z.first_u}, {"last_u", z.last_u}, {"corners_px", corners}});
  }
  return json{{"trapezoids", trapezoids}, {"single_column", t.single_column}, {"crossed_legs", t.crossed_legs}};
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
  };
}

}  // namespace fovx::conformance
