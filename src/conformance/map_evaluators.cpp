// Conformance evaluators for spec/2.5-occupancy.md and EQ-3.6. Cell indices and OctoMap keys are
// arrays of three integers.

#include <cmath>

#include "fovx/conformance/registry.hpp"
#include "fovx/conformance/shared_inputs.hpp"
#include "fovx/core/invalid_argument.hpp"
#include "fovx/map/free_marking.hpp"
#include "fovx/map/grid_index.hpp"
#include "fovx/map/occupancy.hpp"
#include "fovx/map/octree_integration.hpp"
#include "fovx/map/ray_traversal.hpp"
#include "fovx/map/ray_update.hpp"

namespace fovx::conformance {
namespace {

using nlohmann::json;

json cell_json(const CellIndex& c) { return json::array({c.x(), c.y(), c.z()}); }

json eq_2_54(Inputs& in) {
  const Vec3 p = in.vec3("p_i"), t = in.vec3("t_mi");
  return json{{"p_m", cell_json(cell_index(p, t, in.number("d_m")))}};
}

json eq_2_55(Inputs& in) {
  const Vec3 m = in.vec3("p_m");
  const CellIndex index(whole_number(m.x(), "p_m"), whole_number(m.y(), "p_m"), whole_number(m.z(), "p_m"));
  const Vec3 t = in.vec3("t_mi");
  return json{{"p_i", to_json(cell_centre(index, t, in.number("d_m")))}};
}

json octomap_key_eval(Inputs& in) {
  const Vec3 p = in.vec3("p");
  return json{{"key", cell_json(octomap_key(p, in.number("resolution_m")))}};
}

json ray_eval(Inputs& in) {
  const Vec3 origin = in.vec3("origin"), end = in.vec3("end");
  const RayCells ray = ray_cells(origin, end, in.number("resolution_m"));
  json cells = json::array();
  for (const CellIndex& c : ray.traversed) cells.push_back(cell_json(c));
  return json{{"traversed", cells}, {"end_cell", cell_json(ray.end)}};
}

json eq_3_4(Inputs& in) {
  const bool known = in.flag("known");
  const double current = in.number("current");
  const double measured = in.number("measured");
  return json{{"p", andert_cell_probability(known ? std::optional<double>(current) : std::nullopt, measured)}};
}

json eq_3_5(Inputs& in) {
  std::vector<CellSymbol> symbols;
  for (const char c : in.text("symbols")) {
    if (c != 'F' && c != 'O' && c != 'E') throw InvalidArgument("symbols", "holds only F, O and E");
    symbols.push_back(c == 'F' ? CellSymbol::free_or_unknown : c == 'O' ? CellSymbol::occupied : CellSymbol::end);
  }
  const FreeMarkingTolerances t{in.integer("th_free"), in.integer("th_occ")};
  const FreeMarkingOutcome outcome = conditional_free_marking(symbols, t);
  json applied = json::array();
  for (const bool a : outcome.applied) applied.push_back(a);
  return json{{"applied", applied}, {"final_state", std::string(state_name(outcome.final_state))}};
}

json eq_2_56(Inputs& in) { return json{{"o_m", require_binary_state(in.integer("o_m"))}}; }
json eq_2_57(Inputs& in) { return json{{"p_m", require_occupancy_probability(in.number("p_m"))}}; }

json eq_2_58(Inputs& in) {
  const double l = log_odds(in.number("p_m"));
  return json{{"l_m", l}, {"p_m_back", probability_from_log_odds(l)}};
}

json eq_2_59(Inputs& in) {
  const double p = in.number("p_m");
  return json{{"o_m", occupancy_decision(p, in.number("p_unknown"))}};
}

json eq_2_60(Inputs& in) {
  const double previous = in.number("p_previous"), measurement = in.number("p_measurement");
  return json{{"p", bayes_update_probability(previous, measurement, in.number("p_prior"))}};
}

json eq_2_61(Inputs& in) {
  const double previous = in.number("l_previous"), measurement = in.number("l_measurement");
  return json{{"l", bayes_update_log_odds(previous, measurement, in.number("l_prior"))}};
}

ChildLogOdds children_from(Inputs& in) {
  const std::vector<double> values = in.numbers("children");
  if (values.size() != 8) throw ProtocolError("input 'children' must hold exactly 8 log-odds");
  ChildLogOdds children;
  std::copy(values.begin(), values.end(), children.begin());
  return children;
}

json eq_2_62(Inputs& in) { return json{{"mean", parent_log_odds_mean(children_from(in))}}; }
json eq_2_63(Inputs& in) { return json{{"max", parent_log_odds_max(children_from(in))}}; }

json eq_3_6(Inputs& in) {
  const int height = in.integer("height");
  const int n = in.integer("children_per_node");
  return json{{"nodes", complete_tree_node_count(height, n)}};
}

json ray_update_eval(Inputs& in) {
  const Vec3 origin = in.vec3("origin"), end = in.vec3("end");
  const double resolution = in.number("resolution_m");
  json cells = json::array();
  for (const CellUpdate& u : ray_update(origin, end, resolution, inverse_model_from(in))) {
    cells.push_back(json{{"key", cell_json(u.key)}, {"z_m", u.z_m}, {"p", u.p}});
  }
  return json{{"updates", cells}};
}

json octree_integration_eval(Inputs& in) {
  const double resolution = in.number("resolution_m");
  const InverseSensorModel model = inverse_model_from(in);
  octomap::OcTree tree(resolution);
  configure_clamping(tree, in.flag("clamping"));
  for (Inputs& ray : in.objects("rays")) {
    integrate_updates(tree, ray_update(ray.vec3("origin"), ray.vec3("end"), resolution, model));
    ray.finish();
  }
  return json{{"cells", queried_cells(in, tree)}};
}

}  // namespace

// Queried by key for each requested cell: OctoMap may prune equal siblings into their parent.
json queried_cells(Inputs& in, const octomap::OcTree& tree) {
  json cells = json::array();
  for (Inputs& query : in.objects("query")) {
    const Vec3 k = query.vec3("key");
    query.finish();
    const auto key_part = [](double value) {
      const int part = whole_number(value, "key");
      if (part < 0 || part > 65535) throw InvalidArgument("key", "an OctoMap key lies in [0, 65535]");
      return static_cast<octomap::key_type>(part);
    };
    const octomap::OcTreeNode* node = tree.search(octomap::OcTreeKey(key_part(k.x()), key_part(k.y()), key_part(k.z())));
    cells.push_back(node ? json{{"known", true}, {"log_odds", node->getLogOdds()}} : json{{"known", false}});
  }
  return cells;
}

std::vector<Evaluator> map_evaluators() {
  return {
      {"EQ-2.54", eq_2_54},
      {"EQ-2.55", eq_2_55},
      {"EQ-2.56", eq_2_56},
      {"EQ-2.57", eq_2_57},
      {"EQ-2.58", eq_2_58},
      {"EQ-2.59", eq_2_59},
      {"EQ-2.60", eq_2_60},
      {"EQ-2.61", eq_2_61},
      {"EQ-2.62", eq_2_62},
      {"EQ-2.63", eq_2_63},
      {"EQ-3.4", eq_3_4},
      {"EQ-3.5", eq_3_5},
      {"EQ-3.6", eq_3_6},
      {"ALG-octomap-key", octomap_key_eval},
      {"ALG-ray-traversal", ray_eval},
      {"ALG-ray-update", ray_update_eval},
      {"ALG-octree-integration", octree_integration_eval},
  };
}

}  // namespace fovx::conformance
