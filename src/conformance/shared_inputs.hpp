#pragma once
// Inputs that several modules' evaluators read the same way.

#include "conformance/json_io.hpp"
#include "sensors/inverse_sensor_model.hpp"

namespace fovx::conformance {

/// The inverse sensor model from `p_free`, `p_unknown`, `sigma_m`, `eta`, `z_max_m`.
InverseSensorModel inverse_model_from(Inputs& in);

}  // namespace fovx::conformance
