#include "trace/id_dossier.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <regex>

#include "trace/coverage.hpp"

namespace fovx::trace {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines_of(const fs::path& file) {
  std::vector<std::string> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

bool is_heading(const std::string& line) { return line.rfind("#", 0) == 0; }

std::vector<std::string> entry_text(const SpecEntry& e) {
  const std::vector<std::string> lines = lines_of(e.where.file);
  std::vector<std::string> text;
  for (std::size_t k = static_cast<std::size_t>(e.where.line); k < lines.size() && !is_heading(lines[k]); ++k) {
    if (!lines[k].empty() || (!text.empty() && !text.back().empty())) text.push_back(lines[k]);
  }
  while (!text.empty() && text.back().empty()) text.pop_back();
  return text;
}

// The paragraph of the section file that begins "Dissertation", joined into one line.
std::string section_reference(const SpecEntry& e) {
  std::string reference;
  for (const std::string& line : lines_of(e.where.file)) {
    if (reference.empty() && line.rfind("Dissertation", 0) != 0) continue;
    if (line.empty() || is_heading(line)) break;
    reference += (reference.empty() ? "" : " ") + line;
  }
  return reference;
}

bool names_id(const std::string& text, const std::string& id) {
  const std::regex whole("(^|[^A-Za-z0-9.-])" + std::regex_replace(id, std::regex(R"([.])"), R"(\.)") + "([^A-Za-z0-9-]|\\.?$|\\.[^0-9])");
  return std::regex_search(text, whole);
}

// The errata the entry cites, and those whose own text names the ID.
std::vector<std::string> touching_errata(const fs::path& spec_dir, const std::vector<std::string>& text, const std::string& id) {
  const std::regex heading(R"(^## (ERR-\d+\.\d+)\s*(?:—\s*)?(.*)$)");
  std::string joined;
  for (const std::string& line : text) joined += line + "\n";
  std::vector<std::string> errata;
  std::string current, title;
  bool named = false;
  const auto close = [&] {
    if (!current.empty() && (named || names_id(joined, current))) errata.push_back(current + " — " + title);
  };
  for (const std::string& line : lines_of(spec_dir / "errata.md")) {
    std::smatch m;
    if (std::regex_search(line, m, heading)) {
      close();
      current = m[1];
      title = m[2];
      named = false;
    } else if (!current.empty() && names_id(line, id)) {
      named = true;
    }
  }
  close();
  return errata;
}

// The declaration after a "/// spec:" line: the next lines that are not comments, up to ';' or '{'.
std::string signature_after(const Location& where) {
  const std::vector<std::string> lines = lines_of(where.file);
  std::string signature;
  for (std::size_t k = static_cast<std::size_t>(where.line); k < lines.size(); ++k) {
    std::string line = lines[k];
    line.erase(0, line.find_first_not_of(" \t"));
    if (line.rfind("//", 0) == 0) continue;
    if (!signature.empty()) signature += " ";
    signature += line;
    if (line.find(';') != std::string::npos || line.find('{') != std::string::npos) break;
  }
  const auto end = signature.find_first_of(";{");
  signature = signature.substr(0, end);
  signature.erase(signature.find_last_not_of(" ") + 1);
  return signature;
}

std::string test_title(const Location& where) {
  const std::vector<std::string> lines = lines_of(where.file);
  if (where.line < 1 || static_cast<std::size_t>(where.line) > lines.size()) return "";
  std::smatch m;
  const std::string& line = lines[static_cast<std::size_t>(where.line) - 1];
  return std::regex_search(line, m, std::regex(R"(TEST_CASE\s*\(\s*"([^"]*)\")")) ? std::string(m[1]) : "";
}

double largest_number(const nlohmann::json& tol) {
  double largest = 0.0;
  for (const auto& [key, value] : tol.items()) {
    if (value.is_number()) largest = std::max(largest, value.get<double>());
  }
  return largest;
}

std::vector<VectorFileSummary> vector_files(const fs::path& vectors_dir, const std::string& id, std::string& eval_call) {
  std::vector<VectorFileSummary> files;
  std::vector<fs::path> paths;
  if (fs::is_directory(vectors_dir)) {
    for (const auto& entry : fs::directory_iterator(vectors_dir)) {
      if (entry.path().extension() == ".jsonl") paths.push_back(entry.path());
    }
  }
  std::sort(paths.begin(), paths.end());
  for (const fs::path& path : paths) {
    VectorFileSummary s;
    s.file = path.string();
    for (const std::string& line : lines_of(path)) {
      const nlohmann::json v = nlohmann::json::parse(line, nullptr, false);
      if (!v.is_object()) continue;
      if (v.contains("header") && v["header"].is_object()) s.source = v["header"].value("source", "");
      if (v.value("id", "") != id) continue;
      ++s.vectors;
      if (v.contains("error")) {
        ++s.error_vectors;
        continue;
      }
      // The shortest value vector makes the call to try.
      const std::string call = v.contains("in") ? "fovx eval " + id + " <<< '" + v["in"].dump() + "'" : "";
      if (!call.empty() && (eval_call.empty() || call.size() < eval_call.size())) eval_call = call;
      if (v.contains("tol") && v["tol"].is_object() && largest_number(v["tol"]) >= s.largest_tolerance) {
        s.largest_tolerance = largest_number(v["tol"]);
        s.largest_tolerance_why = v["tol"].value("why", "");
      }
    }
    if (s.vectors > 0) files.push_back(s);
  }
  return files;
}

std::string kind_of(const Citation& c) {
  if (c.analytic && c.property) return "analytic, property";
  if (c.analytic) return "analytic";
  if (c.property) return "property";
  return "other";
}

std::vector<std::string> missing_of(const IdDossier& d) {
  std::vector<std::string> missing;
  if (d.entry.planned) missing.push_back("everything: the entry is planned");
  if (d.functions.empty()) missing.push_back("a function with a \"/// spec: " + d.entry.id + "\" doc comment");
  const auto has_kind = [&](const char* kind) {
    return std::any_of(d.tests.begin(), d.tests.end(), [&](const TestSite& t) { return t.kind.find(kind) != std::string::npos; });
  };
  if (!has_kind("analytic")) missing.push_back("an [analytic] test");
  if (!has_kind("property")) missing.push_back("a [property] test");
  int vectors = 0;
  for (const VectorFileSummary& v : d.vectors) vectors += v.vectors;
  if (vectors < kMinVectorsPerId) missing.push_back(std::to_string(kMinVectorsPerId) + " conformance vectors");
  return missing;
}

std::string relative(const std::string& file, const fs::path& root) { return fs::relative(file, root).string(); }

}  // namespace

std::optional<IdDossier> id_dossier(const fs::path& root, const std::string& id) {
  const SpecIndex spec = read_spec(root / "spec");
  const auto entry = std::find_if(spec.entries.begin(), spec.entries.end(), [&](const SpecEntry& e) { return e.id == id; });
  if (entry == spec.entries.end()) return std::nullopt;
  IdDossier d;
  d.entry = *entry;
  d.section_reference = section_reference(*entry);
  d.spec_text = entry_text(*entry);
  d.errata = touching_errata(root / "spec", d.spec_text, id);
  for (const Citation& c : read_code_citations(root / "src")) {
    if (c.id == id && c.implements) d.functions.push_back(FunctionSite{c.where, signature_after(c.where)});
  }
  for (const Citation& c : read_test_citations(root / "tests")) {
    if (c.id == id) d.tests.push_back(TestSite{c.where, test_title(c.where), kind_of(c)});
  }
  d.vectors = vector_files(root / "fixtures" / "vectors", id, d.eval_call);
  d.missing = missing_of(d);
  return d;
}

void print_dossier(const IdDossier& d, const fs::path& root, std::ostream& out) {
  const SpecEntry& e = d.entry;
  out << e.id << " — " << e.title << "\n";
  if (!d.section_reference.empty()) out << "  " << d.section_reference << "\n";
  out << "spec: " << relative(e.where.file, root) << ":" << e.where.line << (e.planned ? " (planned)" : "") << "\n";
  for (const std::string& line : d.spec_text) out << "  | " << line << "\n";
  out << "errata (" << d.errata.size() << "):\n";
  for (const std::string& err : d.errata) out << "  " << err << "\n";
  out << "implemented by (" << d.functions.size() << "):\n";
  for (const FunctionSite& f : d.functions) out << "  " << relative(f.where.file, root) << ":" << f.where.line << "  " << f.signature << "\n";
  out << "tests (" << d.tests.size() << "):\n";
  for (const TestSite& t : d.tests) {
    out << "  " << relative(t.where.file, root) << ":" << t.where.line << "  [" << t.kind << "] " << t.title << "\n";
  }
  out << "vectors:\n";
  for (const VectorFileSummary& v : d.vectors) {
    out << "  " << relative(v.file, root) << ": " << v.vectors << " (" << v.error_vectors << " to be rejected); largest tolerance "
        << v.largest_tolerance << (v.largest_tolerance_why.empty() ? "" : " (" + v.largest_tolerance_why + ")") << "\n"
        << "    oracle: " << v.source << "\n";
  }
  if (!d.eval_call.empty()) out << "try: " << d.eval_call << "\n";
  if (d.missing.empty()) {
    out << "traceability: complete\n";
  } else {
    out << "traceability: missing";
    for (const std::string& m : d.missing) out << " — " << m;
    out << "\n";
  }
}

}  // namespace fovx::trace
