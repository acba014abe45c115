#include "fovx/core/located_json.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include "fovx/core/file_error.hpp"

namespace fovx {
namespace {

using nlohmann::json;

// A member name as a JSON pointer token (RFC 6901: "~" → "~0", "/" → "~1").
std::string escaped_token(const std::string& name) {
  std::string out;
  for (const char c : name) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

// An input iterator over the text that remembers the line of the last non-blank character read, so
// that a SAX event knows where its token was (the lexer reads at most one character ahead).
class LineCountingIterator {
public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  LineCountingIterator(const char* position, int* line, int* token_line) : position_(position), line_(line), token_line_(token_line) {}
  reference operator*() const { return *position_; }
  LineCountingIterator& operator++() {
    const char c = *position_;
    if (c == '\n')
      ++*line_;
    else if (c != ' ' && c != '\t' && c != '\r')
      *token_line_ = *line_;
    ++position_;
    return *this;
  }
  bool operator==(const LineCountingIterator& other) const { return position_ == other.position_; }
  bool operator!=(const LineCountingIterator& other) const { return position_ != other.position_; }

private:
  const char* position_;
  int* line_;
  int* token_line_;
};

// Deeper than any fovx file needs (a scenario nests six levels); it bounds the cost of the pointers,
// which grows with depth, and is documented in docs/dataset.md.
constexpr std::size_t kMaxJsonDepth = 64;

// Builds the pointer → line map from the SAX events; stops at a duplicate member name (which a JSON
// reader would silently resolve to the last one) or a nesting deeper than kMaxJsonDepth.
class LineRecorder : public json::json_sax_t {
public:
  LineRecorder(const int* token_line, std::map<std::string, int>* lines) : token_line_(token_line), lines_(lines) {}

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(json::number_integer_t) override { return value(); }
  bool number_unsigned(json::number_unsigned_t) override { return value(); }
  bool number_float(json::number_float_t, const json::string_t&) override { return value(); }
  bool string(json::string_t&) override { return value(); }
  bool binary(json::binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(json::string_t& name) override {
    stack_.back().key = escaped_token(name);
    if (!lines_->emplace(pointer_here(), *token_line_).second) {
      problem_ = "member '" + name + "' appears twice in one object";
      return false;
    }
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const json::exception&) override { return false; }
  /// Why the events stopped before the end, if they stopped for a reason of ours.
  const std::string& problem() const { return problem_; }

private:
  struct Level {
    bool is_array = false;
    std::size_t index = 0;
    std::string key;
  };
  std::string pointer_here() const {
    std::string p;
    for (const Level& level : stack_) p += "/" + (level.is_array ? std::to_string(level.index) : level.key);
    return p;
  }
  void record_array_element() {
    if (!stack_.empty() && stack_.back().is_array) (*lines_)[pointer_here()] = *token_line_;
  }
  void advance_array() {
    if (!stack_.empty() && stack_.back().is_array) ++stack_.back().index;
  }
  bool value() {
    record_array_element();
    if (stack_.empty()) (*lines_)[""] = *token_line_;
    advance_array();
    return true;
  }
  bool open(bool is_array) {
    if (stack_.size() == kMaxJsonDepth) {
      problem_ = "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels";
      return false;
    }
    record_array_element();
    if (stack_.empty()) (*lines_)[""] = *token_line_;
    stack_.push_back(Level{is_array, 0, ""});
    return true;
  }
  bool close() {
    stack_.pop_back();
    advance_array();
    return true;
  }
  const int* token_line_;
  std::map<std::string, int>* lines_;
  std::vector<Level> stack_;
  std::string problem_;
};

int line_at_offset(const std::string& text, std::size_t offset) {
  const auto end = text.begin() + static_cast<std::ptrdiff_t>(std::min(offset, text.size()));
  return 1 + static_cast<int>(std::count(text.begin(), end, '\n'));
}

std::string type_name(const json& v) { return v.type_name(); }

}  // namespace

LocatedJson parse_located_json(const std::string& text, const std::filesystem::path& file) {
  LocatedJson doc;
  doc.file = file;
  // The line-recording pass comes first: it refuses what the full parse would cost too much for
  // (nesting) or resolve silently (duplicate members).
  int line = 1, token_line = 1;
  LineRecorder recorder(&token_line, &doc.line_of_pointer);
  const char* begin = text.data();
  const bool well_formed = json::sax_parse(LineCountingIterator(begin, &line, &token_line),
                                           LineCountingIterator(begin + text.size(), &line, &token_line), &recorder);
  if (!recorder.problem().empty()) throw FileError(file, token_line, "", recorder.problem());
  try {
    doc.root = json::parse(text);
  } catch (const json::parse_error& e) {
    std::string reason = e.what();
    const auto colon = reason.find("syntax error");
    if (colon != std::string::npos) reason = reason.substr(colon);
    throw FileError(file, line_at_offset(text, e.byte == 0 ? 0 : e.byte - 1), "", "not valid JSON: " + reason);
  } catch (const json::exception& e) {
    // A number beyond double's range (1e400) is no syntax error to the parser but an out_of_range.
    std::string reason = e.what();
    if (const auto bracket = reason.find("] "); bracket != std::string::npos) reason = reason.substr(bracket + 2);
    if (reason.size() > 200) reason = reason.substr(0, 200) + "…";
    throw FileError(file, token_line, "", "not valid JSON: " + reason);
  }
  if (!well_formed) throw FileError(file, token_line, "", "not valid JSON");
  return doc;
}

LocatedJson read_located_json(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FileError(file, 0, "", "cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_located_json(text.str(), file);
}

JsonField::JsonField(const LocatedJson& document, std::string pointer) : document_(&document), pointer_(std::move(pointer)) {}

const json& JsonField::value() const { return document_->root.at(json::json_pointer(pointer_)); }

int JsonField::line() const {
  std::string p = pointer_;
  for (;;) {
    const auto found = document_->line_of_pointer.find(p);
    if (found != document_->line_of_pointer.end()) return found->second;
    if (p.empty()) return 0;
    p.erase(p.rfind('/'));
  }
}

void JsonField::fail(const std::string& reason) const {
  throw FileError(document_->file, line(), pointer_.empty() ? "" : pointer_.substr(1), reason);
}

bool JsonField::has(const std::string& key) const { return value().is_object() && value().contains(key); }

JsonField JsonField::operator[](const std::string& key) const {
  if (!value().is_object()) fail("must be an object, not " + type_name(value()));
  if (!value().contains(key)) fail("the required member '" + key + "' is missing");
  return JsonField(*document_, pointer_ + "/" + escaped_token(key));
}

std::optional<JsonField> JsonField::optional(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return (*this)[key];
}

std::vector<JsonField> JsonField::elements() const {
  if (!value().is_array()) fail("must be an array, not " + type_name(value()));
  std::vector<JsonField> out;
  for (std::size_t i = 0; i < value().size(); ++i) out.emplace_back(*document_, pointer_ + "/" + std::to_string(i));
  return out;
}

std::vector<std::string> JsonField::keys() const {
  if (!value().is_object()) fail("must be an object, not " + type_name(value()));
  std::vector<std::pair<int, std::string>> ordered;
  for (const auto& item : value().items()) {
    ordered.emplace_back((*this)[item.key()].line(), item.key());
  }
  std::stable_sort(ordered.begin(), ordered.end());
  std::vector<std::string> out;
  for (auto& [line, key] : ordered) out.push_back(std::move(key));
  return out;
}

void JsonField::require_only_keys(const std::vector<std::string>& allowed) const {
  if (!value().is_object()) fail("must be an object, not " + type_name(value()));
  for (const auto& item : value().items()) {
    if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      (*this)[item.key()].fail("unknown member (expected one of: " + list + ")");
    }
  }
}

double JsonField::number() const {
  if (!value().is_number()) fail("must be a number, not " + type_name(value()));
  const double v = value().get<double>();
  if (!std::isfinite(v)) fail("must be finite");
  return v;
}

double JsonField::number_in(double lo, double hi) const {
  const double v = number();
  if (v < lo || v > hi) {
    std::ostringstream range;
    range << "must lie in [" << lo << ", " << hi << "], got " << v;
    fail(range.str());
  }
  return v;
}

double JsonField::positive() const {
  const double v = number();
  if (!(v > 0.0)) fail("must be > 0, got " + value().dump());
  return v;
}

double JsonField::positive_at_most(double hi) const {
  const double v = positive();
  if (v > hi) fail("must be ≤ " + json(hi).dump() + ", got " + value().dump());
  return v;
}

double JsonField::non_negative() const {
  const double v = number();
  if (v < 0.0) fail("must be ≥ 0, got " + value().dump());
  return v;
}

int JsonField::integer_in(int lo, int hi) const {
  if (!value().is_number_integer()) fail("must be an integer, not " + value().dump());
  const auto v = value().get<long long>();
  if (v < lo || v > hi) {
    fail("must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(v));
  }
  return static_cast<int>(v);
}

std::string JsonField::text() const {
  if (!value().is_string()) fail("must be a string, not " + type_name(value()));
  return value().get<std::string>();
}

bool JsonField::flag() const {
  if (!value().is_boolean()) fail("must be true or false, not " + value().dump());
  return value().get<bool>();
}

Vec3 JsonField::vec3() const {
  const auto items = elements();
  if (items.size() != 3) fail("must be an array of 3 numbers, got " + std::to_string(items.size()));
  return Vec3(items[0].number(), items[1].number(), items[2].number());
}

}  // namespace fovx
