#include "geometry/ros_frames.hpp"

namespace fovx {

Mat3 rotation_l_from_ros_laser() {
  Mat3 R;
  // The columns are rl's axes in l: forward is l's viewing axis z, left is −x (l's x points right),
  // up is −y (l's y points down).
  R << 0, -1, 0,
       0, 0, -1,
       1, 0, 0;
  return R;
}

}  // namespace fovx
