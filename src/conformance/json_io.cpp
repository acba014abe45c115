#include "fovx/conformance/json_io.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fovx/core/index.hpp"
#include "fovx/core/invalid_argument.hpp"

namespace fovx::conformance {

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

std::string indexed(const std::string& list, std::size_t index) { return list + "[" + std::to_string(index) + "]"; }

int whole_number(double value, const std::string& argument) {
  if (!(std::abs(value) < 1e9) || value != std::floor(value)) throw InvalidArgument(argument, "must be a whole number within ±10⁹");
  return static_cast<int>(value);
}

int Inputs::integer(const std::string& name) { return whole_number(number(name), name); }

std::vector<double> Inputs::numbers(const std::string& name) {
  const nlohmann::json& value = take(name);
  if (!value.is_array()) throw ProtocolError(where(name) + " must be an array of numbers");
  std::vector<double> out;
  for (const auto& item : value) out.push_back(number_from(item, where(name)));
  return out;
}

cv::Mat Inputs::image(const std::string& name) {
  const nlohmann::json& value = take(name);
  const bool rectangular =
      value.is_array() && !value.empty() && value[0].is_array() && !value[0].empty() &&
      std::all_of(value.begin(), value.end(), [&](const nlohmann::json& row) { return row.is_array() && row.size() == value[0].size(); });
  if (!rectangular) throw ProtocolError(where(name) + " must be a non-empty rectangular array of rows");
  cv::Mat m(static_cast<int>(value.size()), static_cast<int>(value[0].size()), CV_64F);
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < m.cols; ++c) m.at<double>(r, c) = number_from(value[to_index(r)][to_index(c)], where(name));
  }
  return m;
}

cv::Mat Inputs::grey_image(const std::string& name) {
  const cv::Mat values = image(name);
  for (int r = 0; r < values.rows; ++r) {
    for (int c = 0; c < values.cols; ++c) {
      const double v = values.at<double>(r, c);
      // NaN fails every comparison, so it is caught here too.
      if (!(v >= 0.0 && v <= 255.0 && v == std::floor(v))) throw InvalidArgument(name, "must hold integers 0…255");
    }
  }
  cv::Mat grey;
  values.convertTo(grey, CV_8U);
  return grey;
}

bool Inputs::flag(const std::string& name) {
  const nlohmann::json& value = take(name);
  if (!value.is_boolean()) throw ProtocolError(where(name) + " must be true or false");
  return value.get<bool>();
}

std::string Inputs::text(const std::string& name) {
  const nlohmann::json& value = take(name);
  if (!value.is_string()) throw ProtocolError(where(name) + " must be a string");
  return value.get<std::string>();
}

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

nlohmann::json image_to_json(const cv::Mat& image) {
  cv::Mat values;
  image.convertTo(values, CV_64F);
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < values.rows; ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < values.cols; ++c) row.push_back(values.at<double>(r, c));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace fovx::conformance
