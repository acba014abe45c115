#pragma once
// spec: spec/conformance.md — the table of spec IDs that `fovx eval` and `fovx conform` can evaluate.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "fovx/conformance/json_io.hpp"

namespace fovx::conformance {

/// Evaluates one spec entry: reads named inputs, returns named outputs.
using Evaluate = nlohmann::json (*)(Inputs& in);

struct Evaluator {
  std::string_view id;
  Evaluate evaluate;
};

/// One module's evaluators; each module provides one such list.
std::vector<Evaluator> geometry_evaluators();
std::vector<Evaluator> sensor_evaluators();
std::vector<Evaluator> edge_evaluators();
std::vector<Evaluator> map_evaluators();
std::vector<Evaluator> calibration_evaluators();
std::vector<Evaluator> fusion_evaluators();
std::vector<Evaluator> validation_evaluators();

/// All evaluators of the library, sorted by ID.
const std::vector<Evaluator>& all_evaluators();

/// The evaluator of spec entry id; throws ProtocolError for an unknown ID.
const Evaluator& evaluator_of(std::string_view id);

/// Evaluates spec entry id on a JSON object of inputs. Throws ProtocolError for an unknown ID or
/// missing/extra inputs and fovx::InvalidArgument when the library rejects a value, or when accepted
/// inputs give an output that is not finite (named by the inputs: they overflow it together).
nlohmann::json evaluate(std::string_view id, const nlohmann::json& inputs);

}  // namespace fovx::conformance
