#pragma once
// Input checks shared by every module. Each throws fovx::InvalidArgument naming the argument,
// so that no NaN or out-of-domain value travels silently into a result.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <string_view>

namespace fovx {

/// A number as the messages print it: 17 significant digits, so that the value is the one given.
std::string number_text(double value);

void require_finite(double value, std::string_view argument);
void require_finite(const Eigen::Ref<const Eigen::MatrixXd>& value, std::string_view argument);
void require_in_range(double value, double lo, double hi, std::string_view argument);

/// An interval end that is another input ("z_max_m"): the message names it beside its value, so that
/// a bad bound is found by its name although the check fails on the value it bounds.
struct NamedBound {
  std::string_view name;
  double value;
};
void require_in_range(double value, double lo, NamedBound hi, std::string_view argument);
void require_in_range(double value, NamedBound lo, double hi, std::string_view argument);

/// A quantity computed from finite inputs must be finite: when it is not, the inputs overflow (or
/// divide by a subnormal) together and no single one is to blame, so the message names them all
/// ("distortion_px" from "A1, A2, A3, B1, B2, C1, C2, r0_px and q_ideal_px").
void require_finite_result(const Eigen::Ref<const Eigen::MatrixXd>& value, std::string_view quantity, std::string_view inputs);
/// The open interval (lo, hi): a probability that must be neither certain nor impossible.
void require_in_open_range(double value, double lo, double hi, std::string_view argument);
void require_non_negative(double value, std::string_view argument);
void require_positive(double value, std::string_view argument);

/// The same checks on a member of an argument, named argument + member ("plane" + ".normal"). The name
/// is put together only when the check fails: these run in the fusion's per-point loops.
void require_finite(double value, std::string_view argument, std::string_view member);
void require_finite(const Eigen::Ref<const Eigen::MatrixXd>& value, std::string_view argument, std::string_view member);
void require_in_range(double value, double lo, double hi, std::string_view argument, std::string_view member);
void require_positive(double value, std::string_view argument, std::string_view member);
/// > 0 and not NaN, +∞ allowed: a reach without limit (the camera's Z_max,F of Table 4.2).
void require_positive_or_infinite(double value, std::string_view argument, std::string_view member = "");

/// argument[index], e.g. "tail_px[3]".
std::string indexed_name(std::string_view argument, std::size_t index);

/// Every point of a list finite; the first that is not is named argument[i] ("tail_px[3]"), so that a
/// generic helper further down does not report its own parameter's name.
template <typename Points>
void require_finite_each(const Points& points, std::string_view argument) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) require_finite(points[i], indexed_name(argument, i));
  }
}

/// Tolerance on max|RᵀR − I| for a matrix to count as a rotation (spec/conventions.md).
inline constexpr double kRotationTolerance = 1e-8;

/// Requires a proper rotation: finite, orthonormal within kRotationTolerance, det = +1.
void require_rotation(const Eigen::Matrix3d& R, std::string_view argument);
/// Requires a rigid homogeneous transform: rotation block, finite translation, last row (0 0 0 1).
void require_rigid_transform(const Eigen::Matrix4d& T, std::string_view argument);

}  // namespace fovx
