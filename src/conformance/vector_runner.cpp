#include "fovx/conformance/vector_runner.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>

#include "fovx/conformance/registry.hpp"
#include "fovx/core/invalid_argument.hpp"

namespace fovx::conformance {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

struct Tolerance {
  double abs = 0.0;
  double rel = 0.0;
};

/// A line that does not follow the vector-file format.
class MalformedVector : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

Tolerance tolerance_from(const json& vector) {
  const auto it = vector.find("tol");
  if (it == vector.end() || !it->is_object()) throw MalformedVector("missing object 'tol'");
  const auto why = it->find("why");
  if (why == it->end() || !why->is_string() || why->get_ref<const std::string&>().empty()) {
    throw MalformedVector("'tol' must say 'why' that tolerance");
  }
  Tolerance tol;
  for (auto [name, field] : {std::pair{"abs", &tol.abs}, std::pair{"rel", &tol.rel}}) {
    const auto value = it->find(name);
    if (value == it->end()) continue;
    if (!value->is_number() || value->get<double>() < 0.0) throw MalformedVector(std::string("'tol.") + name + "' must be a number >= 0");
    *field = value->get<double>();
  }
  return tol;
}

std::string text(const json& value) { return value.dump(); }

// Compares expected against actual; returns a description of the first difference, if any.
// Actual may carry outputs the vector does not mention: a vector checks the outputs it names.
std::optional<std::string> difference(const json& expected, const json& actual, const Tolerance& tol, const std::string& path) {
  if (expected.is_number()) {
    if (!actual.is_number()) return path + ": expected a number, got " + text(actual);
    const double e = expected.get<double>(), a = actual.get<double>();
    if (std::abs(a - e) <= tol.abs + tol.rel * std::abs(e)) return std::nullopt;
    std::ostringstream msg;
    msg.precision(17);
    msg << path << ": expected " << e << ", got " << a << " (|diff| " << std::abs(a - e) << " > abs " << tol.abs << " + rel " << tol.rel
        << "·|expected|)";
    return msg.str();
  }
  if (expected.is_array()) {
    if (!actual.is_array() || actual.size() != expected.size()) {
      return path + ": expected an array of " + std::to_string(expected.size()) + ", got " + text(actual);
    }
    for (std::size_t i = 0; i < expected.size(); ++i) {
      if (auto d = difference(expected[i], actual[i], tol, path + "[" + std::to_string(i) + "]")) return d;
    }
    return std::nullopt;
  }
  if (expected.is_object()) {
    if (!actual.is_object()) return path + ": expected an object, got " + text(actual);
    for (const auto& [key, value] : expected.items()) {
      const auto it = actual.find(key);
      if (it == actual.end()) return path + "." + key + ": missing in the output";
      if (auto d = difference(value, *it, tol, path + "." + key)) return d;
    }
    return std::nullopt;
  }
  if (expected != actual) return path + ": expected " + text(expected) + ", got " + text(actual);
  return std::nullopt;
}

const json& field(const json& vector, const char* name) {
  const auto it = vector.find(name);
  if (it == vector.end()) throw MalformedVector(std::string("missing field '") + name + "'");
  return *it;
}

// Runs one vector; returns the failure description, or nothing when it passes.
std::optional<std::string> run_vector(const json& vector) {
  if (!vector.is_object()) throw MalformedVector("a vector must be a JSON object");
  const json& id = field(vector, "id");
  if (!id.is_string()) throw MalformedVector("'id' must be a string");
  const json& in = field(vector, "in");
  const std::string id_text = id.get<std::string>();
  if (vector.contains("error")) {
    const json& argument = vector["error"];
    if (!argument.is_string()) throw MalformedVector("'error' must name the rejected argument");
    // A domain error or a limit of fovx's (spec/conformance.md): fovx must reject both.
    if (const auto kind = vector.find("error_kind");
        kind != vector.end() && (!kind->is_string() || (*kind != "domain" && *kind != "limit"))) {
      throw MalformedVector("'error_kind' must be 'domain' or 'limit'");
    }
    try {
      const json out = evaluate(id_text, in);
      return id_text + ": expected rejection of argument '" + argument.get<std::string>() + "', got " + text(out);
    } catch (const InvalidArgument& e) {
      if (e.argument() == argument.get<std::string>()) return std::nullopt;
      return id_text + ": expected rejection of argument '" + argument.get<std::string>() + "', got: " + e.what();
    }
  }
  const Tolerance tol = tolerance_from(vector);
  const json& expected = field(vector, "out");
  if (!expected.is_object() || expected.empty()) throw MalformedVector("'out' must name at least one output");
  try {
    if (auto d = difference(expected, evaluate(id_text, in), tol, "out")) return id_text + ": " + *d;
  } catch (const InvalidArgument& e) {
    return id_text + ": rejected its input: " + e.what();
  }
  return std::nullopt;
}

std::vector<fs::path> vector_files(const std::vector<fs::path>& paths) {
  std::vector<fs::path> files;
  for (const fs::path& p : paths) {
    if (!fs::is_directory(p)) {
      files.push_back(p);
      continue;
    }
    std::vector<fs::path> in_dir;
    for (const auto& entry : fs::directory_iterator(p)) {
      if (entry.is_regular_file() && entry.path().extension() == ".jsonl") in_dir.push_back(entry.path());
    }
    std::sort(in_dir.begin(), in_dir.end());
    files.insert(files.end(), in_dir.begin(), in_dir.end());
  }
  return files;
}

void check_header(const json& line) {
  const auto it = line.find("header");
  if (it == line.end() || !it->is_object()) throw MalformedVector("the first line must be {\"header\": {...}}");
  const auto source = it->find("source");
  if (source == it->end() || !source->is_string() || source->get_ref<const std::string&>().empty()) {
    throw MalformedVector("the header must say in 'source' how the values were obtained");
  }
}

ConformanceCounts run_file(const fs::path& file, std::ostream& out, const std::string& only_id) {
  ConformanceCounts counts;
  std::ifstream in(file);
  if (!in) {
    out << file.string() << ": cannot be read\n";
    ++counts.failed;
    return counts;
  }
  std::string line;
  bool header_seen = false;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = file.string() + ":" + std::to_string(number) + ": ";
    try {
      const json parsed = json::parse(line);
      if (!header_seen) {
        check_header(parsed);
        header_seen = true;
        continue;
      }
      if (!only_id.empty() && parsed.is_object() && parsed.value("id", "") != only_id) continue;
      if (auto failure = run_vector(parsed)) {
        out << where << "FAIL " << *failure << "\n";
        ++counts.failed;
      } else {
        ++counts.passed;
      }
    } catch (const json::exception& e) {
      out << where << "malformed vector: " << e.what() << "\n";
      ++counts.failed;
    } catch (const std::exception& e) {
      out << where << (dynamic_cast<const MalformedVector*>(&e) ? "malformed vector: " : "FAIL ") << e.what() << "\n";
      ++counts.failed;
      header_seen = true;
    }
  }
  if (!header_seen) {
    out << file.string() << ": holds no header and no vectors\n";
    ++counts.failed;
  } else if (only_id.empty() && counts.passed + counts.failed == 0) {
    out << file.string() << ": holds a header but no vector\n";
    ++counts.failed;
  }
  out << file.string() << ": " << counts.passed << " passed, " << counts.failed << " failed\n";
  return counts;
}

}  // namespace

ConformanceCounts run_vector_files(const std::vector<fs::path>& paths, std::ostream& out, const std::string& only_id) {
  ConformanceCounts total;
  const std::vector<fs::path> files = vector_files(paths);
  if (files.empty()) {
    out << "no vector files found\n";
    ++total.failed;
  }
  for (const fs::path& file : files) {
    const ConformanceCounts counts = run_file(file, out, only_id);
    total.passed += counts.passed;
    total.failed += counts.failed;
  }
  if (!only_id.empty() && total.passed + total.failed == 0) {
    out << "no vector of " << only_id << " in these files\n";
    ++total.failed;
  }
  out << total.passed << " passed, " << total.failed << " failed\n";
  return total;
}

}  // namespace fovx::conformance
