#pragma once
// The fixed-size vectors and matrices every module uses; core/ owns them so that it depends on nothing
// else of ours. Frame names follow spec/conventions.md.

#include <Eigen/Core>

namespace fovx {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;

}  // namespace fovx
