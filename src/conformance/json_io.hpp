#pragma once
// spec: spec/conformance.md — reading named inputs from a JSON object and writing named outputs.
// Numbers may be written as the strings "NaN", "Infinity" and "-Infinity" so that bad-input vectors
// can reach the library's own checks; JSON itself has no non-finite numbers.

#include <algorithm>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "fovx/geometry/types.hpp"

namespace fovx::conformance {

/// The request did not follow the protocol (not the library rejecting a value: that is InvalidArgument).
class ProtocolError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A JSON number (or "NaN", "Infinity", "-Infinity") as a double; where names it in the error.
double number_from(const nlohmann::json& value, const std::string& where);

/// value as an int when it is a whole number within ±10⁹; fovx::InvalidArgument naming argument otherwise
/// (a cast of anything else is undefined).
int whole_number(double value, const std::string& argument);

/// "list[index]": how a rejection names an element of a list input (segments[1], U[3]).
std::string indexed(const std::string& list, std::size_t index);

/// Named inputs of one evaluation; every input must be read exactly once (finish() rejects extras).
class Inputs {
public:
  explicit Inputs(const nlohmann::json& object, std::string prefix = "");

  double number(const std::string& name);
  /// A whole number within ±10⁹; fovx::InvalidArgument naming the input otherwise.
  int integer(const std::string& name);
  /// A vector of N numbers, written as a flat array.
  template <int N>
  Eigen::Matrix<double, N, 1> vector(const std::string& name);
  /// A Rows×Cols matrix, written as an array of rows.
  template <int Rows, int Cols>
  Eigen::Matrix<double, Rows, Cols> matrix(const std::string& name);
  Vec3 vec3(const std::string& name) { return vector<3>(name); }
  Mat3 mat3(const std::string& name) { return matrix<3, 3>(name); }
  Mat4 mat4(const std::string& name) { return matrix<4, 4>(name); }
  /// An array of numbers of any length.
  std::vector<double> numbers(const std::string& name);
  /// A non-empty rectangular array of rows of numbers (an image), as CV_64F.
  cv::Mat image(const std::string& name);
  /// The same holding only integers 0…255 (else InvalidArgument naming it), as CV_8U.
  cv::Mat grey_image(const std::string& name);
  /// A boolean.
  bool flag(const std::string& name);
  /// A string.
  std::string text(const std::string& name);
  /// An array of nested objects, each with named inputs of its own (e.g. navigation solutions).
  std::vector<Inputs> objects(const std::string& name);
  /// Throws ProtocolError naming the first input that no one read.
  void finish() const;

private:
  const nlohmann::json& take(const std::string& name);
  std::string where(const std::string& name) const;

  const nlohmann::json* object_;
  std::string prefix_;  ///< the path of a nested object, e.g. "navigation[2]."
  std::set<std::string> used_;
};

template <int N>
Eigen::Matrix<double, N, 1> Inputs::vector(const std::string& name) {
  const nlohmann::json& value = take(name);
  if (!value.is_array() || value.size() != N) {
    throw ProtocolError(where(name) + " must be an array of " + std::to_string(N) + " numbers");
  }
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v(i) = number_from(value[static_cast<std::size_t>(i)], where(name));
  return v;
}

template <int Rows, int Cols>
Eigen::Matrix<double, Rows, Cols> Inputs::matrix(const std::string& name) {
  const nlohmann::json& value = take(name);
  const std::string shape = std::to_string(Rows) + "x" + std::to_string(Cols);
  auto is_row = [](const nlohmann::json& row) { return row.is_array() && row.size() == Cols; };
  if (!value.is_array() || value.size() != Rows || !std::all_of(value.begin(), value.end(), is_row)) {
    throw ProtocolError(where(name) + " must be a " + shape + " array of rows");
  }
  Eigen::Matrix<double, Rows, Cols> m;
  for (int r = 0; r < Rows; ++r) {
    for (int c = 0; c < Cols; ++c) {
      m(r, c) = number_from(value[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)], where(name));
    }
  }
  return m;
}

/// An image as an array of rows.
nlohmann::json image_to_json(const cv::Mat& image);

/// A vector as a flat array, a matrix as an array of rows.
template <typename Derived>
nlohmann::json to_json(const Eigen::MatrixBase<Derived>& m) {
  nlohmann::json out = nlohmann::json::array();
  if (m.cols() == 1) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) out.push_back(m(i, 0));
    return out;
  }
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    out.push_back(row);
  }
  return out;
}

}  // namespace fovx::conformance
