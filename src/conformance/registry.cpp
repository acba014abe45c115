#include "fovx/conformance/registry.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "fovx/core/invalid_argument.hpp"

namespace fovx::conformance {
namespace {

// The path of the answer's first number that is not finite ("R_o_from_b[0][1]"), if any: nlohmann
// writes NaN and ±inf as null, which a reader of the protocol would take for an absent value.
std::optional<std::string> first_non_finite_output(const nlohmann::json& value, const std::string& path) {
  if (value.is_number_float() && !std::isfinite(value.get<double>())) return path;
  if (value.is_object()) {
    for (const auto& [key, inner] : value.items()) {
      if (auto found = first_non_finite_output(inner, path.empty() ? key : path + "." + key)) return found;
    }
  }
  if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (auto found = first_non_finite_output(value[i], path + "[" + std::to_string(i) + "]")) return found;
    }
  }
  return std::nullopt;
}

// A function that returns a non-finite value for inputs it accepted: they overflow the result
// together (a beam diameter at a range of 1e308 m), and the answer is refused naming them all.
void require_finite_outputs(const nlohmann::json& out, const nlohmann::json& inputs) {
  const auto output = first_non_finite_output(out, "");
  if (!output) return;
  std::ostringstream names;
  for (const auto& [key, inner] : inputs.items()) names << (names.tellp() > 0 ? ", " : "") << key;
  throw InvalidArgument(names.str(), "give a non-finite " + *output + " (the result overflows a double)");
}

}  // namespace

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
  require_finite_outputs(out, inputs);
  return out;
}

}  // namespace fovx::conformance
