#pragma once
// Inputs that several modules' evaluators read the same way.

#include "fovx/conformance/json_io.hpp"
#include "fovx/geometry/navigation_history.hpp"
#include "fovx/geometry/rotation.hpp"
#include "fovx/sensors/camera.hpp"
#include "fovx/sensors/inverse_sensor_model.hpp"

namespace octomap {
class OcTree;
}

namespace fovx::conformance {

/// The inverse sensor model from `p_free`, `p_unknown`, `sigma_m`, `eta`, `z_max_m`.
InverseSensorModel inverse_model_from(Inputs& in);

/// The cells of `query` (objects with an OctoMap `key`) in tree: `known` and, if so, `log_odds`.
nlohmann::json queried_cells(Inputs& in, const octomap::OcTree& tree);

/// Euler angles from `phi_rad`, `theta_rad`, `psi_rad`.
EulerAngles euler_from(Inputs& in);

/// A navigation solution from `t_nav_s`, `t_o_b_m`, `v_o_b_m_s`, `a_o_b_m_s2`, the Euler angles and their rates.
NavigationSolution navigation_from(Inputs& in);

/// The solutions of `navigation` (objects as navigation_from reads them), published when valid.
NavigationHistory navigation_history_from(Inputs& in);

/// A pinhole camera from `width_px`, `height_px`, `fx_px`, `fy_px`, `cx_px`, `cy_px` (no distortion).
Camera camera_from(Inputs& in);

/// The same with the OpenCV distortion `k1`, `k2`, `p1`, `p2`, `k3`, checked.
Camera distorted_camera_from(Inputs& in);

}  // namespace fovx::conformance
