#pragma once
// spec: spec/conformance.md — reading named inputs from a JSON object and writing named outputs.
// Numbers may be written as the strings "NaN", "Infinity" and "-Infinity" so that bad-input vectors
// can reach the library's own checks; JSON itself has no non-finite numbers.

#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/types.hpp"

namespace fovx::conformance {

/// The request did not follow the protocol (not the library rejecting a value: that is InvalidArgument).
class ProtocolError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Named inputs of one evaluation; every input must be read exactly once (finish() rejects extras).
class Inputs {
public:
  explicit Inputs(const nlohmann::json& object, std::string prefix = "");

  double number(const std::string& name);
  Vec3 vec3(const std::string& name);
  Mat3 mat3(const std::string& name);
  Mat4 mat4(const std::string& name);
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

nlohmann::json to_json(const Vec3& v);
nlohmann::json to_json(const Mat3& m);
nlohmann::json to_json(const Mat4& m);

}  // namespace fovx::conformance
