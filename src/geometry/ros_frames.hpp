#pragma once
// spec/conventions.md, "ROS frames (REP-103)": our sensor frames against ROS's, for results that ROS
// tools read. A ROS camera's optical frame (x right, y down, z forward) is our c itself; a ROS laser
// frame (x forward along the main viewing axis, y left, z up, scanning in its x–y plane) is turned
// against our l.

#include "geometry/types.hpp"

namespace fovx {

/// R_l_from_rl: a vector in a ROS laser frame rl written in our l (x_rl = z_l, y_rl = −x_l, z_rl = −y_l).
Mat3 rotation_l_from_ros_laser();

}  // namespace fovx
