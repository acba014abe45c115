#pragma once
// A fused run's inputs (pipeline/fusion_run_inputs.hpp) from the command line's request: `fovx map --fusion`
// and `fovx validate` start from it.

#include <iosfwd>
#include <memory>
#include <nlohmann/json.hpp>

#include "fovx/cli/map_command.hpp"
#include "fovx/pipeline/fusion_run_inputs.hpp"

namespace fovx::cli {

/// Reads request.dataset_dir (its problems to err) and checks the request's fusion parameters: a
/// FileError for a dataset without a directory, scans or navigation, an InvalidArgument naming the
/// parameter otherwise. Held by pointer: the inputs refer to it.
std::unique_ptr<FusionRunInputs> fusion_run_inputs(const MapRequest& request, const std::string& command, std::ostream& err);

/// The parameters of a fused run and what its sampling counted, for the JSON summaries.
nlohmann::ordered_json fusion_json(const FusionRequest& request, const FusionModelParameters& parameters,
                                   const FusedMapStatistics& statistics);

}  // namespace fovx::cli
