#include "fovx/core/require.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#include "fovx/core/invalid_argument.hpp"

namespace fovx {
namespace {

[[noreturn]] void fail(std::string_view argument, const std::string& reason) { throw InvalidArgument(std::string(argument), reason); }

struct NonFiniteElement {
  std::string position;  // "(r,c)"
  double value;
};

std::optional<NonFiniteElement> first_non_finite(const Eigen::Ref<const Eigen::MatrixXd>& value) {
  if (value.allFinite()) return std::nullopt;  // the common case, vectorised: these checks run per point
  for (Eigen::Index r = 0; r < value.rows(); ++r) {
    for (Eigen::Index c = 0; c < value.cols(); ++c) {
      if (std::isfinite(value(r, c))) continue;
      std::ostringstream position;
      position << "(" << r << "," << c << ")";
      return NonFiniteElement{position.str(), value(r, c)};
    }
  }
  return std::nullopt;
}

std::string member_name(std::string_view argument, std::string_view member) { return std::string(argument).append(member); }

}  // namespace

std::string number_text(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

std::string indexed_name(std::string_view argument, std::size_t index) { return std::string(argument) + "[" + std::to_string(index) + "]"; }

void require_finite(double value, std::string_view argument) {
  if (!std::isfinite(value)) fail(argument, "must be finite (got " + number_text(value) + ")");
}

void require_finite(const Eigen::Ref<const Eigen::MatrixXd>& value, std::string_view argument) {
  if (const auto e = first_non_finite(value)) {
    fail(argument, "element " + e->position + " must be finite (got " + number_text(e->value) + ")");
  }
}

void require_in_range(double value, double lo, double hi, std::string_view argument) {
  require_finite(value, argument);
  if (value < lo || value > hi) {
    fail(argument, "must lie in [" + number_text(lo) + ", " + number_text(hi) + "] (got " + number_text(value) + ")");
  }
}

namespace {

// [lo, hi] with the names of the ends that are other inputs: "[0, z_max_m] = [0, 30]".
void require_in_named_range(double value, NamedBound lo, NamedBound hi, std::string_view argument) {
  require_finite(value, argument);
  if (value < lo.value || value > hi.value) {
    fail(argument, "must lie in [" + std::string(lo.name) + ", " + std::string(hi.name) + "] = [" + number_text(lo.value) + ", " +
                       number_text(hi.value) + "] (got " + number_text(value) + ")");
  }
}

}  // namespace

void require_in_range(double value, double lo, NamedBound hi, std::string_view argument) {
  require_in_named_range(value, NamedBound{number_text(lo), lo}, hi, argument);
}

void require_in_range(double value, NamedBound lo, double hi, std::string_view argument) {
  require_in_named_range(value, lo, NamedBound{number_text(hi), hi}, argument);
}

void require_finite_result(const Eigen::Ref<const Eigen::MatrixXd>& value, std::string_view quantity, std::string_view inputs) {
  if (const auto e = first_non_finite(value)) {
    fail(quantity, "element " + e->position + " is " + number_text(e->value) + " although its inputs (" + std::string(inputs) +
                       ") are finite: they overflow");
  }
}

void require_in_open_range(double value, double lo, double hi, std::string_view argument) {
  require_finite(value, argument);
  if (value <= lo || value >= hi) {
    fail(argument, "must lie in (" + number_text(lo) + ", " + number_text(hi) + "), ends excluded (got " + number_text(value) + ")");
  }
}

void require_non_negative(double value, std::string_view argument) {
  require_finite(value, argument);
  if (value < 0.0) fail(argument, "must be >= 0 (got " + number_text(value) + ")");
}

void require_positive(double value, std::string_view argument) {
  require_finite(value, argument);
  if (value <= 0.0) fail(argument, "must be > 0 (got " + number_text(value) + ")");
}

void require_finite(double value, std::string_view argument, std::string_view member) {
  if (!std::isfinite(value)) require_finite(value, member_name(argument, member));
}

void require_finite(const Eigen::Ref<const Eigen::MatrixXd>& value, std::string_view argument, std::string_view member) {
  if (!value.allFinite()) require_finite(value, member_name(argument, member));
}

void require_in_range(double value, double lo, double hi, std::string_view argument, std::string_view member) {
  if (!(value >= lo && value <= hi)) require_in_range(value, lo, hi, member_name(argument, member));
}

void require_positive(double value, std::string_view argument, std::string_view member) {
  if (!(std::isfinite(value) && value > 0.0)) require_positive(value, member_name(argument, member));
}

void require_positive_or_infinite(double value, std::string_view argument, std::string_view member) {
  if (value == std::numeric_limits<double>::infinity()) return;
  if (member.empty()) {
    require_positive(value, argument);
  } else {
    require_positive(value, argument, member);
  }
}

void require_rotation(const Eigen::Matrix3d& R, std::string_view argument) {
  require_finite(R, argument);
  const double orthonormality_error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthonormality_error > kRotationTolerance) {
    fail(argument, "is not orthonormal (max|R^T R - I| = " + number_text(orthonormality_error) + ")");
  }
  if (R.determinant() < 0.0) fail(argument, "is a reflection (det = -1), not a rotation");
}

void require_rigid_transform(const Eigen::Matrix4d& T, std::string_view argument) {
  require_finite(T, argument);
  const Eigen::RowVector4d last_row = T.row(3);
  if (last_row != Eigen::RowVector4d(0, 0, 0, 1)) fail(argument, "last row must be exactly (0 0 0 1)");
  require_rotation(T.topLeftCorner<3, 3>(), argument);
}

}  // namespace fovx
