#pragma once
// JSON files read for people: every value remembers the line it was written on, so that a missing,
// mistyped or out-of-range field is reported as file:line and field (core/file_error.hpp).

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fovx/core/vector_types.hpp"

namespace fovx {

/// A parsed JSON document with the line of every value, keyed by JSON pointer ("/laser/max_range_m").
struct LocatedJson {
  std::filesystem::path file;
  nlohmann::json root;
  std::map<std::string, int> line_of_pointer;
};

/// Reads and parses a file; a syntax error or an unreadable file is a FileError with its line.
LocatedJson read_located_json(const std::filesystem::path& file);
/// Parses text that came from file (for tests and for generated documents).
LocatedJson parse_located_json(const std::string& text, const std::filesystem::path& file);

/// One value of a LocatedJson; every accessor checks type and range and names file, line and field.
class JsonField {
public:
  /// The document must outlive the field.
  JsonField(const LocatedJson& document, std::string pointer);
  static JsonField root_of(const LocatedJson& document) { return JsonField(document, ""); }

  const std::string& pointer() const { return pointer_; }
  int line() const;
  bool has(const std::string& key) const;
  JsonField operator[](const std::string& key) const;  ///< a required member
  std::optional<JsonField> optional(const std::string& key) const;
  std::vector<JsonField> elements() const;  ///< the elements of an array
  std::vector<std::string> keys() const;    ///< the member names of an object, in order

  double number() const;                         ///< finite
  double number_in(double lo, double hi) const;  ///< finite and within [lo, hi]
  double positive() const;
  double positive_at_most(double hi) const;  ///< finite, > 0 and ≤ hi
  double non_negative() const;
  int integer_in(int lo, int hi) const;
  std::string text() const;
  bool flag() const;
  Vec3 vec3() const;  ///< an array of three finite numbers

  /// A FileError at this value's line naming this field.
  [[noreturn]] void fail(const std::string& reason) const;

  /// Rejects members other than the allowed ones (a misspelt optional key would otherwise be ignored).
  void require_only_keys(const std::vector<std::string>& allowed) const;

private:
  const nlohmann::json& value() const;
  const LocatedJson* document_;
  std::string pointer_;
};

}  // namespace fovx
