#include "conformance/json_io.hpp"

#include <limits>

namespace fovx::conformance {
namespace {

double number_from(const nlohmann::json& value, const std::string& where) {
  if (value.is_number()) return value.get<double>();
  if (value.is_string()) {
    const auto& text = value.get_ref<const std::string&>();
    if (text == "NaN") return std::numeric_limits<double>::quiet_NaN();
    if (text == "Infinity") return std::numeric_limits<double>::infinity();
    if (text == "-Infinity") return -std::numeric_limits<double>::infinity();
  }
  throw ProtocolError(where + " must be a number (or \"NaN\", \"Infinity\", \"-Infinity\")");
}

template <int Rows, int Cols>
Eigen::Matrix<double, Rows, Cols> matrix_from(const nlohmann::json& value, const std::string& where) {
  const std::string shape = std::to_string(Rows) + "x" + std::to_string(Cols);
  if (!value.is_array() || value.size() != Rows) throw ProtocolError(where + " must be a " + shape + " array of rows");
  Eigen::Matrix<double, Rows, Cols> m;
  for (int r = 0; r < Rows; ++r) {
    const auto& row = value[static_cast<std::size_t>(r)];
    if (!row.is_array() || row.size() != Cols) throw ProtocolError(where + " must be a " + shape + " array of rows");
    for (int c = 0; c < Cols; ++c) {
      m(r, c) = number_from(row[static_cast<std::size_t>(c)], where + "[" + std::to_string(r) + "][" +
                                                                  std::to_string(c) + "]");
    }
  }
  return m;
}

}  // namespace

Inputs::Inputs(const nlohmann::json& object, std::string prefix) : object_(&object), prefix_(std::move(prefix)) {
  if (!object.is_object()) {
    throw ProtocolError(prefix_.empty() ? "the inputs must be a JSON object"
                                        : "input '" + prefix_.substr(0, prefix_.size() - 1) + "' must be a JSON object");
  }
}

std::string Inputs::where(const std::string& name) const { return "input '" + prefix_ + name + "'"; }

const nlohmann::json& Inputs::take(const std::string& name) {
  const auto it = object_->find(name);
  if (it == object_->end()) throw ProtocolError("missing " + where(name));
  used_.insert(name);
  return *it;
}

double Inputs::number(const std::string& name) { return number_from(take(name), where(name)); }

Vec3 Inputs::vec3(const std::string& name) {
  const nlohmann::json& value = take(name);
  if (!value.is_array() || value.size() != 3) throw ProtocolError(where(name) + " must be an array of 3 numbers");
  Vec3 v;
  for (int i = 0; i < 3; ++i) v(i) = number_from(value[static_cast<std::size_t>(i)], where(name));
  return v;
}

Mat3 Inputs::mat3(const std::string& name) { return matrix_from<3, 3>(take(name), where(name)); }
Mat4 Inputs::mat4(const std::string& name) { return matrix_from<4, 4>(take(name), where(name)); }

std::vector<Inputs> Inputs::objects(const std::string& name) {
  const nlohmann::json& value = take(name);
  if (!value.is_array()) throw ProtocolError(where(name) + " must be an array of objects");
  std::vector<Inputs> items;
  items.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    items.emplace_back(value[i], prefix_ + name + "[" + std::to_string(i) + "].");
  }
  return items;
}

void Inputs::finish() const {
  for (const auto& [key, value] : object_->items()) {
    if (!used_.contains(key)) throw ProtocolError("unexpected " + where(key));
  }
}

nlohmann::json to_json(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

template <typename Matrix>
nlohmann::json rows_to_json(const Matrix& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json to_json(const Mat3& m) { return rows_to_json(m); }
nlohmann::json to_json(const Mat4& m) { return rows_to_json(m); }

}  // namespace fovx::conformance
