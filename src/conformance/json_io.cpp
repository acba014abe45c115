#include "conformance/json_io.hpp"

#include <limits>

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

}  // namespace fovx::conformance
