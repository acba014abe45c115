#include "fovx/trace/id_dossier.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <regex>
#include <set>

#include "fovx/trace/coverage.hpp"

namespace fovx::trace {
namespace {

namespace fs = std::filesystem;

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

// The ID as a whole word: EQ-2.2 is not found in EQ-2.20, nor ERR-4.1 in ERR-4.10.
std::regex whole_id_pattern(const std::string& id) {
  return std::regex("(^|[^A-Za-z0-9.-])" + std::regex_replace(id, std::regex(R"([.])"), R"(\.)") + "([^A-Za-z0-9-]|\\.?$|\\.[^0-9])");
}

std::vector<ErratumText> read_errata(const fs::path& errata_file) {
  const std::regex heading(R"(^## (ERR-\d+\.\d+)\s*(?:—\s*)?(.*)$)");
  std::vector<ErratumText> errata;
  for (const std::string& line : lines_of(errata_file)) {
    std::smatch m;
    if (std::regex_search(line, m, heading)) {
      errata.push_back(ErratumText{m[1], m[2], {}});
    } else if (line.rfind("## ", 0) == 0 || line.rfind("# ", 0) == 0) {
      errata.push_back(ErratumText{});
    } else if (!errata.empty()) {
      errata.back().lines.push_back(line);
    }
  }
  std::erase_if(errata, [](const ErratumText& e) { return e.id.empty(); });
  return errata;
}

// The errata the entry cites, and those whose own text names the ID.
std::vector<std::string> touching_errata(const std::vector<ErratumText>& errata, const std::vector<std::string>& text,
                                         const std::string& id) {
  static const std::regex erratum_id(R"(ERR-\d+\.\d+)");
  std::set<std::string> cited;
  for (const std::string& line : text) {
    for (std::sregex_iterator it(line.begin(), line.end(), erratum_id), end; it != end; ++it) cited.insert((*it)[0]);
  }
  const std::regex self = whole_id_pattern(id);
  std::vector<std::string> touching;
  for (const ErratumText& e : errata) {
    const bool named = std::any_of(e.lines.begin(), e.lines.end(), [&](const std::string& line) { return std::regex_search(line, self); });
    if (named || cited.contains(e.id)) touching.push_back(e.id + " — " + e.title);
  }
  return touching;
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

std::vector<VectorFileRecords> read_vector_records(const fs::path& vectors_dir) {
  std::vector<fs::path> paths;
  if (fs::is_directory(vectors_dir)) {
    for (const auto& entry : fs::directory_iterator(vectors_dir)) {
      if (entry.path().extension() == ".jsonl") paths.push_back(entry.path());
    }
  }
  std::sort(paths.begin(), paths.end());
  std::vector<VectorFileRecords> files;
  for (const fs::path& path : paths) {
    VectorFileRecords f{path.string(), "", {}};
    const std::vector<std::string> lines = lines_of(path);
    for (std::size_t k = 0; k < lines.size(); ++k) {
      const nlohmann::json v = nlohmann::json::parse(lines[k], nullptr, false);
      if (!v.is_object()) continue;
      if (v.contains("header") && v["header"].is_object()) f.source = v["header"].value("source", "");
      if (!v.contains("id") || !v["id"].is_string()) continue;
      VectorRecord r{v["id"], static_cast<int>(k) + 1, v.contains("error"), v.contains("in") ? v["in"].dump() : "", 0.0, ""};
      if (v.contains("tol") && v["tol"].is_object()) {
        r.largest_tolerance = largest_number(v["tol"]);
        r.tolerance_why = v["tol"].value("why", "");
      }
      f.vectors.push_back(std::move(r));
    }
    files.push_back(std::move(f));
  }
  return files;
}

std::vector<VectorFileSummary> vector_files(const std::vector<VectorFileRecords>& files, const std::string& id, IdDossier& d) {
  std::vector<VectorFileSummary> summaries;
  for (const VectorFileRecords& f : files) {
    VectorFileSummary s;
    s.file = f.file;
    s.source = f.source;
    for (const VectorRecord& v : f.vectors) {
      if (v.id != id) continue;
      ++s.vectors;
      if (v.error) {
        ++s.error_vectors;
        continue;
      }
      // The shortest value vector makes the call to try.
      const std::string call = v.in_json.empty() ? "" : "fovx eval " + id + " <<< '" + v.in_json + "'";
      if (!call.empty() && (d.eval_call.empty() || call.size() < d.eval_call.size())) {
        d.eval_call = call;
        d.eval_vector = Location{f.file, v.line};
      }
      if (v.largest_tolerance >= s.largest_tolerance) {
        s.largest_tolerance = v.largest_tolerance;
        s.largest_tolerance_why = v.tolerance_why;
      }
    }
    if (s.vectors > 0) summaries.push_back(s);
  }
  return summaries;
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

// At most max_bytes of text, not cutting a UTF-8 sequence.
std::string utf8_prefix(const std::string& text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return text;
  std::size_t end = max_bytes;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
  return text.substr(0, end);
}

std::string relative(const std::string& file, const fs::path& root) { return fs::relative(file, root).string(); }

}  // namespace

TraceSources read_trace_sources(const fs::path& root, const fs::path& seed_file) {
  TraceSources sources;
  sources.root = root;
  sources.spec = read_spec(root / "spec");
  sources.errata = read_errata(root / "spec" / "errata.md");
  sources.code = read_code_citations(root / "src");
  sources.tests = read_test_citations(root / "tests");
  sources.vectors = read_vector_records(root / "fixtures" / "vectors");
  if (!seed_file.empty() && fs::is_regular_file(seed_file)) {
    sources.seed_file = seed_file;
    sources.seed_lines = lines_of(seed_file);
  }
  return sources;
}

std::optional<IdDossier> id_dossier(const TraceSources& sources, const std::string& id) {
  const std::vector<SpecEntry>& entries = sources.spec.entries;
  const auto entry = std::find_if(entries.begin(), entries.end(), [&](const SpecEntry& e) { return e.id == id; });
  if (entry == entries.end()) return std::nullopt;
  IdDossier d;
  d.entry = *entry;
  d.section_reference = section_reference(*entry);
  d.spec_text = entry_text(*entry);
  if (id.rfind("EQ-", 0) == 0) d.printed = seed_lines_printing(sources.seed_lines, id.substr(3));
  d.errata = touching_errata(sources.errata, d.spec_text, id);
  for (const Citation& c : sources.code) {
    if (c.id == id && c.implements) d.functions.push_back(FunctionSite{c.where, signature_after(c.where)});
  }
  for (const Citation& c : sources.tests) {
    if (c.id == id) d.tests.push_back(TestSite{c.where, test_title(c.where), kind_of(c)});
  }
  d.vectors = vector_files(sources.vectors, id, d);
  d.missing = missing_of(d);
  return d;
}

std::optional<IdDossier> id_dossier(const fs::path& root, const std::string& id) { return id_dossier(read_trace_sources(root), id); }

std::optional<std::string> equation_number_of(const std::string& query) {
  static const std::regex forms(R"(^\s*(?:EQ-|(?:eqn?|equation|Gl|Gleichung)\.?\s*|\\tag\{|\()?\s*(\d+\.\d+)\s*[)}]?\s*$)",
                                std::regex::icase);
  std::smatch m;
  if (!std::regex_match(query, m, forms)) return std::nullopt;
  return std::string(m[1]);
}

std::vector<std::string> errata_naming_equation(const std::vector<ErratumText>& errata, const std::string& number) {
  const std::regex whole("(^|[^0-9.])" + std::regex_replace(number, std::regex(R"([.])"), R"(\.)") + "([^0-9]|\\.?$|\\.[^0-9])");
  std::vector<std::string> naming;
  for (const ErratumText& e : errata) {
    const bool named = std::regex_search(e.title, whole) ||
                       std::any_of(e.lines.begin(), e.lines.end(), [&](const std::string& line) { return std::regex_search(line, whole); });
    if (named) naming.push_back(e.id + " — " + e.title);
  }
  return naming;
}

std::vector<SeedLine> seed_lines_printing(const std::vector<std::string>& seed_lines, const std::string& number) {
  const std::string parenthesised = "(" + number + ")", tagged = "\\tag{" + number + "}";
  std::vector<SeedLine> display, prose;
  for (std::size_t k = 0; k < seed_lines.size(); ++k) {
    const std::string& line = seed_lines[k];
    if (line.find(parenthesised) == std::string::npos && line.find(tagged) == std::string::npos) continue;
    (line.rfind("$$", 0) == 0 ? display : prose).push_back(SeedLine{static_cast<int>(k) + 1, line});
  }
  display.insert(display.end(), prose.begin(), prose.end());
  return display;
}

std::string conform_command(const IdDossier& d, const fs::path& root) {
  std::string command = "fovx conform";
  for (const VectorFileSummary& v : d.vectors) command.append(" ").append(relative(v.file, root));
  return command.append(" --id ").append(d.entry.id);
}

void print_dossier(const IdDossier& d, const fs::path& root, std::ostream& out) {
  const SpecEntry& e = d.entry;
  out << e.id << " — " << e.title << "\n";
  if (!d.section_reference.empty()) out << "  " << d.section_reference << "\n";
  for (const SeedLine& printed : d.printed) {
    const std::string shown = utf8_prefix(printed.text, 160);
    out << "  printed (seed line " << printed.line << "): " << shown << (shown.size() < printed.text.size() ? " …" : "") << "\n";
  }
  out << "spec: " << relative(e.where.file, root) << ":" << e.where.line << (e.planned ? " (planned)" : "") << "\n";
  for (const std::string& line : d.spec_text) out << "  | " << line << "\n";
  out << "errata (" << d.errata.size() << "):\n";
  for (const std::string& err : d.errata) out << "  " << err << "\n";
  out << "implemented by (" << d.functions.size() << "):\n";
  for (const FunctionSite& f : d.functions)
    out << "  " << relative(f.where.file, root) << ":" << f.where.line << "  " << f.signature << "\n";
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
  if (!d.vectors.empty()) out << "check: " << conform_command(d, root) << "\n";
  // A call longer than a few lines would push the dossier off the screen; its vector is named instead.
  constexpr std::size_t kLongestCallShown = 240;
  if (d.eval_call.size() > kLongestCallShown) {
    out << "try: fovx eval " << e.id << " with the inputs (\"in\") of " << relative(d.eval_vector.file, root) << ":" << d.eval_vector.line
        << " on stdin (" << d.eval_call.size() << " characters; the --html page shows the whole call)\n";
  } else if (!d.eval_call.empty()) {
    out << "try: " << d.eval_call << "\n";
  }
  if (d.missing.empty()) {
    out << "traceability: complete\n";
  } else {
    out << "traceability: missing";
    for (const std::string& m : d.missing) out << " — " << m;
    out << "\n";
  }
}

}  // namespace fovx::trace
