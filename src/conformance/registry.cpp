#include "conformance/registry.hpp"

#include <algorithm>

namespace fovx::conformance {

const std::vector<Evaluator>& all_evaluators() {
  static const std::vector<Evaluator> table = [] {
    std::vector<Evaluator> all = geometry_evaluators();
    for (const Evaluator& e : sensor_evaluators()) all.push_back(e);
    for (const Evaluator& e : edge_evaluators()) all.push_back(e);
    for (const Evaluator& e : map_evaluators()) all.push_back(e);
    for (const Evaluator& e : calibration_evaluators()) all.push_back(e);
    for (const Evaluator& e : fusion_evaluators()) all.push_back(e);
    for (const Evaluator& e : validation_evaluators()) all.push_back(e);
    std::sort(all.begin(), all.end(), [](const Evaluator& a, const Evaluator& b) { return a.id < b.id; });
    return all;
  }();
  return table;
}

const Evaluator& evaluator_of(std::string_view id) {
  const auto& table = all_evaluators();
  const auto it = std::find_if(table.begin(), table.end(), [&](const Evaluator& e) { return e.id == id; });
  if (it == table.end()) {
    throw ProtocolError("unknown spec ID '" + std::string(id) + "' (`fovx eval --list` shows the known ones)");
  }
  return *it;
}

nlohmann::json evaluate(std::string_view id, const nlohmann::json& inputs) {
  const Evaluator& evaluator = evaluator_of(id);
  Inputs in(inputs);
  nlohmann::json out = evaluator.evaluate(in);
  in.finish();
  return out;
}

}  // namespace fovx::conformance
