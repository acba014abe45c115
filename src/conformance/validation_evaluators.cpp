// The conformance evaluators of §4.6 (spec/4.6-validation.md).
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>

#include "fovx/conformance/registry.hpp"
#include "fovx/core/error_context.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/core/require.hpp"
#include "fovx/map/octree_integration.hpp"
#include "fovx/validation/cell_plane_cut.hpp"
#include "fovx/validation/contingency_table.hpp"
#include "fovx/validation/detection_curves.hpp"
#include "fovx/validation/detection_measures.hpp"
#include "fovx/validation/extension_ceiling.hpp"
#include "fovx/validation/ground_plane.hpp"
#include "fovx/validation/validation_trees.hpp"

namespace fovx::conformance {
namespace {

using nlohmann::json;

json cell_plane_cut_eval(Inputs& in) {
  const Vec3 centre = in.vec3("centre"), point = in.vec3("plane_point");
  const double edge = in.number("edge_m");
  return json{{"cut", plane_cuts_cell(centre, edge, point, in.vec3("plane_normal"))}};
}

// A tree from flat quadruples x, y, z (a point in the cell) and log-odds.
// OctoMap keys a coordinate by casting coordinate / resolution to int unchecked: only the tree's cube
// of 2^16 cells a side may reach it (found by fuzz_eval with an infinite coordinate).
double tree_coordinate(double value, double resolution_m, const std::string& name) {
  if (!inside_octree_cube(value, resolution_m)) {
    throw InvalidArgument(name, "a cell centre must lie inside the tree's cube, |x| < 32768 · resolution_m");
  }
  return value;
}

octomap::OcTree tree_from(Inputs& in, const std::string& name, double resolution_m) {
  const std::vector<double> flat = in.numbers(name);
  if (flat.size() % 4 != 0) throw ProtocolError("'" + name + "' must hold x, y, z, log-odds quadruples");
  octomap::OcTree tree(resolution_m);
  for (std::size_t k = 0; k < flat.size(); k += 4) {
    if (!(std::abs(flat[k + 3]) < 1e30)) throw InvalidArgument(name, "a log-odds value must be finite (|l| < 1e30)");
    tree.setNodeValue(octomap::point3d(static_cast<float>(tree_coordinate(flat[k], resolution_m, name)),
                                       static_cast<float>(tree_coordinate(flat[k + 1], resolution_m, name)),
                                       static_cast<float>(tree_coordinate(flat[k + 2], resolution_m, name))),
                      static_cast<float>(flat[k + 3]));
  }
  tree.updateInnerOccupancy();
  return tree;
}

// Flat x, y, z triples of points in o.
std::vector<Vec3> points_from(Inputs& in, const std::string& name) {
  const std::vector<double> flat = in.numbers(name);
  if (flat.size() % 3 != 0) throw ProtocolError("'" + name + "' must hold x, y, z triples");
  std::vector<Vec3> points;
  for (std::size_t k = 0; k < flat.size(); k += 3) points.emplace_back(flat[k], flat[k + 1], flat[k + 2]);
  return points;
}

double positive_resolution(Inputs& in) {
  const double resolution = in.number("resolution_m");
  // OctoMap takes its reciprocal: a subnormal resolution would make it infinite.
  if (!(resolution >= 1e-4 && resolution <= 1e4)) throw InvalidArgument("resolution_m", "must lie in [1e-4, 1e4] m");
  return resolution;
}

json contingency_table_eval(Inputs& in) {
  const double resolution = positive_resolution(in);
  const octomap::OcTree test = tree_from(in, "test_cells", resolution);
  const octomap::OcTree signal = tree_from(in, "signal_cells", resolution);
  const std::string volume = in.text("volume");
  if (volume != "tree_leaves" && volume != "known_volume") throw InvalidArgument("volume", "must be \"tree_leaves\" or \"known_volume\"");
  const TableOptions options{volume == "tree_leaves" ? TableVolume::tree_leaves : TableVolume::known_volume, in.integer("tree_height")};
  const ContingencyTable t = contingency_table(test, signal, options);
  return json{{"n_hi", t.n_hi}, {"n_fa", t.n_fa}, {"n_tr", t.n_tr}, {"n_occ", t.n_occ()}, {"n", t.n}};
}

ContingencyTable table_from(Inputs& in) {
  ContingencyTable t;
  t.n_hi = in.integer("n_hi");
  t.n_fa = in.integer("n_fa");
  t.n_tr = in.integer("n_tr");
  // n reaches 8^12, beyond the integers of the protocol: a whole JSON number up to 2^53, checked before
  // the conversion (a double out of range has no long long).
  const double n = in.number("n");
  if (!(n >= 0.0 && n <= 9007199254740992.0) || n != std::floor(n)) throw InvalidArgument("n", "must be a whole number in [0, 2^53]");
  t.n = static_cast<long long>(n);
  return t;
}

json eq_4_16(Inputs& in) { return json{{"value", hit_rate_minus_false_alarm_rate(table_from(in))}}; }

json sensitivity_index_eval(Inputs& in) {
  const ContingencyTable t = table_from(in);
  const double d_prime = sensitivity_index(t);
  const double h = (static_cast<double>(t.n_hi) + 0.5) / (static_cast<double>(t.n_tr) + 1.0);
  return json{{"d_prime", d_prime}, {"z_hit_rate", standard_normal_quantile(h)}};
}

json ground_plane_eval(Inputs& in) {
  const GroundPlaneFit fit = ground_plane_fit(points_from(in, "ground_hits_o_m"), in.integer("total_hits"));
  return json{{"centroid_m", to_json(fit.plane.centroid)},
              {"count", fit.count},
              {"share", fit.share},
              {"max_m", fit.max_m},
              {"median_m", fit.median_m},
              {"upper_quartile_m", fit.upper_quartile_m}};
}

// A few numbers may ask for every column of the tree's 65536² (hours of work); a vector needs few.
constexpr long long kMaxEvaluatedColumns = 1'000'000;

void require_few_columns(const CellColumns& region, double resolution_m) {
  const long long columns =
      static_cast<long long>(std::max(0, region.max_north - region.min_north + 1)) * std::max(0, region.max_east - region.min_east + 1);
  if (columns > kMaxEvaluatedColumns) {
    throw InvalidArgument("north_m, east_m", "hold " + std::to_string(columns) + " columns of resolution_m = " + number_text(resolution_m) +
                                                 " m; the conformance evaluates at most 10^6");
  }
}

// The cells the ground plane cuts in the columns whose centres lie in north_m × east_m, as their centres
// sorted by north, east, down.
json validation_trees_eval(Inputs& in) {
  const double resolution = positive_resolution(in);
  const std::vector<double> north = in.numbers("north_m"), east = in.numbers("east_m");
  if (north.size() != 2 || east.size() != 2) throw ProtocolError("'north_m' and 'east_m' must each hold a minimum and a maximum");
  const octomap::OcTree tree(resolution);
  const CellColumns region{
      tree.coordToKey(tree_coordinate(north[0], resolution, "north_m")), tree.coordToKey(tree_coordinate(north[1], resolution, "north_m")),
      tree.coordToKey(tree_coordinate(east[0], resolution, "east_m")), tree.coordToKey(tree_coordinate(east[1], resolution, "east_m"))};
  require_few_columns(region, resolution);
  Plane plane;
  plane.centroid = in.vec3("plane_point");
  plane.normal = in.vec3("plane_normal");
  const OccupiedCells cells = ground_plane_cells(plane, region, resolution);
  std::vector<octomap::point3d> centres;
  for (const std::uint64_t k : cells.keys) centres.push_back(tree.keyToCoord(unpacked_key(k)));
  std::sort(centres.begin(), centres.end(), [](const octomap::point3d& a, const octomap::point3d& b) {
    return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
  });
  std::vector<double> flat;
  for (const octomap::point3d& c : centres) flat.insert(flat.end(), {c.x(), c.y(), c.z()});
  return json{{"count", cells.count()}, {"centres_m", flat}};
}

// The cells holding the flat triples of points named name.
OccupiedCells cells_from(Inputs& in, const std::string& name, double resolution_m) {
  const auto points = points_from(in, name);
  require_finite_each(points, name);
  return cells_of_points(points, resolution_m, name);
}

// One increment against the three signals, each tree given by points in its occupied cells.
json detection_curves_eval(Inputs& in) {
  const double resolution = positive_resolution(in);
  const auto cells = [&](const std::string& name) { return cells_from(in, name, resolution); };
  const IncrementCells increment{0, 0.0, cells("laser_cells"), cells("fused_cells")};
  const ValidationSignals signals{cells("ot_t_cells"), cells("ot_s_cells"), cells("ot_g_cells")};
  const int tree_height = in.integer("tree_height");
  // The library names its ValidationSignals member; the protocol gives OT_S and OT_T as these two lists.
  const DetectionRow r = with_inputs_named({"signals.ot_s"}, "ot_s_cells", "against the occupied cells of OT_T, ot_t_cells",
                                           [&] { return detection_curves({increment}, signals, tree_height).front(); });
  return json{{"t_l_n_hi", r.t_l.n_hi}, {"t_l_n_fa", r.t_l.n_fa},
              {"t_f_n_hi", r.t_f.n_hi}, {"t_f_n_fa", r.t_f.n_fa},
              {"s_f_n_hi", r.s_f.n_hi}, {"s_f_n_fa", r.s_f.n_fa},
              {"s_f_n_tr", r.s_f.n_tr}, {"g_f_n_hi", r.g_f->n_hi},
              {"n_pl", r.n_pl()},       {"d_s_f_printed", printed_d_prime_s_f(r)}};
}

json extension_ceiling_eval(Inputs& in) {
  const double resolution = positive_resolution(in);
  const auto cells = [&](const std::string& name) { return cells_from(in, name, resolution); };
  const CeilingSignals signals{cells("ot_t_cells"), cells("ot_s_cells"), cells("camera_cells"), cells("camera_obstacle_cells"),
                               cells("laser_true_cells")};
  const OccupiedCells fused = cells("fused_cells");
  const auto named = [](auto f) {
    return with_inputs_named({"signals.ot_s"}, "ot_s_cells", "against the occupied cells of OT_T, ot_t_cells",
                             [&] { return with_inputs_named({"signals.ot_t"}, "ot_t_cells", "the occupied cells of OT_T", f); });
  };
  const ExtensionCeiling c = named([&] { return extension_ceiling(signals); });
  const double share = named([&] { return share_of_ceiling(signals, fused); });
  json out{{"plane_beyond_ot_t", c.plane_beyond_ot_t},
           {"seen_plane", c.seen_plane},
           {"camera_only_obstacles", c.camera_only_obstacles},
           {"attainable_d_s_f_printed", c.attainable_d_s_f_printed},
           {"share_defined", !std::isnan(share)}};
  if (!std::isnan(share)) out["share_of_ceiling"] = share;
  return out;
}

}  // namespace

std::vector<Evaluator> validation_evaluators() {
  return {
      {"ALG-cell-plane-cut", cell_plane_cut_eval},
      {"ALG-contingency-table", contingency_table_eval},
      {"EQ-4.16", eq_4_16},
      {"ALG-sensitivity-index", sensitivity_index_eval},
      {"ALG-ground-plane", ground_plane_eval},
      {"ALG-validation-trees", validation_trees_eval},
      {"ALG-detection-curves", detection_curves_eval},
      {"ALG-extension-ceiling", extension_ceiling_eval},
  };
}

}  // namespace fovx::conformance
