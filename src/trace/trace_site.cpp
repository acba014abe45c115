#include "fovx/trace/trace_site.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "fovx/core/atomic_file.hpp"
#include "fovx/report/html_report.hpp"
#include "fovx/trace/coverage.hpp"

namespace fovx::trace {
namespace {

namespace fs = std::filesystem;
using report::html_escaped;

bool is_comment(const std::string& line) {
  const auto first = line.find_first_not_of(" \t");
  return first != std::string::npos && line.compare(first, 2, "//") == 0;
}

// Braces outside strings, characters and comments; raw strings R"d(…)d" included.
struct BraceScanner {
  int depth = 0;
  bool opened = false;
  bool ended = false;
  std::string raw_end;  ///< inside a raw string: its closing ")d\""

  void scan(const std::string& line) {
    for (std::size_t k = 0; k < line.size() && !ended; ++k) {
      if (!raw_end.empty()) {
        const auto close = line.find(raw_end, k);
        if (close == std::string::npos) return;
        k = close + raw_end.size() - 1;
        raw_end.clear();
        continue;
      }
      const char c = line[k];
      if (c == '/' && k + 1 < line.size() && line[k + 1] == '/') return;
      if (c == 'R' && line.compare(k, 2, "R\"") == 0) {
        const auto paren = line.find('(', k + 2);
        if (paren == std::string::npos) return;
        raw_end.assign(1, ')');
        raw_end.append(line, k + 2, paren - k - 2);
        raw_end.push_back('"');
        k = paren;
      } else if (c == '"' || c == '\'') {
        for (++k; k < line.size() && line[k] != c; ++k) k += line[k] == '\\';
      } else if (c == '{') {
        ++depth;
        opened = true;
      } else if (c == '}') {
        ended = --depth == 0 && opened;
      } else if (c == ';' && !opened) {
        ended = true;
      }
    }
  }
};

std::string page(const std::string& title, const std::string& up, const std::string& body) {
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << html_escaped(title) << "</title>\n"
       << "<style>body{font-family:sans-serif;max-width:70em;margin:1em auto;padding:0 1em;color:#222}"
          "pre{background:#f6f6f6;padding:.5em;overflow-x:auto;font-size:90%}table{border-collapse:collapse}"
          "td,th{border:1px solid #ccc;padding:2px 6px;text-align:left;vertical-align:top}"
          ".missing{color:#a00}.complete{color:#070}code{background:#f0f0f0}nav{margin-bottom:1em}"
          "pre .n{color:#999;user-select:none}</style></head>\n<body>\n<nav><a href=\""
       << up << "index.html\">coverage and search</a> · <a href=\"" << up << "errata.html\">errata</a></nav>\n"
       << body << "</body></html>\n";
  return html.str();
}

std::string id_page_name(const std::string& id) { return id + ".html"; }

std::string erratum_id(const std::string& line) { return line.substr(0, line.find(' ')); }

std::string relative(const std::string& file, const fs::path& root) { return fs::relative(file, root).string(); }

std::string listing(const std::vector<SourceLine>& lines) {
  std::string html = "<pre>";
  for (const SourceLine& l : lines) html += "<span class=\"n\">" + std::to_string(l.line) + "</span>  " + html_escaped(l.text) + "\n";
  return html + "</pre>\n";
}

class ExcerptCache {
public:
  std::vector<SourceLine> excerpt(const std::string& file, int line, int max_lines) {
    auto it = files_.find(file);
    if (it == files_.end()) it = files_.emplace(file, lines_of(file)).first;
    return source_excerpt(it->second, line, max_lines);
  }

private:
  std::map<std::string, std::vector<std::string>> files_;
};

std::string status_html(const IdDossier& d) {
  if (d.missing.empty()) return "<p class=\"complete\">traceability: complete</p>\n";
  std::string html = "<p class=\"missing\">traceability: missing";
  for (const std::string& m : d.missing) html += " — " + html_escaped(m);
  return html + "</p>\n";
}

std::string printed_html(const IdDossier& d, const TraceSources& sources) {
  if (d.entry.id.rfind("EQ-", 0) != 0) return "";
  std::string html = "<h2>Printed in the dissertation</h2>\n";
  if (sources.seed_file.empty()) return html + "<p>No seed text was given (<code>fovx trace --html DIR --seed FILE</code>).</p>\n";
  if (d.printed.empty()) return html + "<p>The seed prints no equation (" + html_escaped(d.entry.id.substr(3)) + ").</p>\n";
  std::vector<SourceLine> lines;
  for (const SeedLine& s : d.printed) lines.push_back(SourceLine{s.line, s.text});
  return html + "<p>" + html_escaped(sources.seed_file.filename().string()) + ", the lines that print its number:</p>\n" + listing(lines);
}

std::string id_page(const IdDossier& d, const TraceSources& sources, ExcerptCache& cache) {
  const fs::path& root = sources.root;
  const SpecEntry& e = d.entry;
  std::ostringstream b;
  b << "<h1 id=\"entry\">" << html_escaped(e.id + " — " + e.title) << "</h1>\n" << status_html(d);
  if (!d.section_reference.empty()) b << "<p>" << html_escaped(d.section_reference) << "</p>\n";
  b << printed_html(d, sources);
  b << "<h2>Spec entry</h2>\n<p><code>" << html_escaped(relative(e.where.file, root)) << ":" << e.where.line << "</code>"
    << (e.planned ? " (planned)" : "") << "</p>\n<pre>";
  for (const std::string& line : d.spec_text) b << html_escaped(line) << "\n";
  b << "</pre>\n<h2>Errata (" << d.errata.size() << ")</h2>\n<ul>\n";
  for (const std::string& err : d.errata) {
    b << "<li><a href=\"../errata.html#" << erratum_id(err) << "\">" << html_escaped(err) << "</a></li>\n";
  }
  b << "</ul>\n<h2>Implemented by (" << d.functions.size() << ")</h2>\n";
  for (const FunctionSite& f : d.functions) {
    b << "<h3><code>" << html_escaped(relative(f.where.file, root)) << ":" << f.where.line << "</code></h3>\n"
      << listing(cache.excerpt(f.where.file, f.where.line, 60));
  }
  b << "<h2>Tests (" << d.tests.size() << ")</h2>\n";
  for (const TestSite& t : d.tests) {
    b << "<h3>[" << html_escaped(t.kind) << "] " << html_escaped(t.title) << " — <code>" << html_escaped(relative(t.where.file, root))
      << ":" << t.where.line << "</code></h3>\n"
      << listing(cache.excerpt(t.where.file, t.where.line, 80));
  }
  b << "<h2>Conformance vectors</h2>\n<table><tr><th>file</th><th>vectors</th><th>to be rejected</th><th>largest tolerance</th>"
       "<th>oracle</th></tr>\n";
  for (const VectorFileSummary& v : d.vectors) {
    std::ostringstream tol;
    tol << v.largest_tolerance;
    b << "<tr><td><code>" << html_escaped(relative(v.file, root)) << "</code></td><td>" << v.vectors << "</td><td>" << v.error_vectors
      << "</td><td>" << tol.str() << (v.largest_tolerance_why.empty() ? "" : " (" + html_escaped(v.largest_tolerance_why) + ")")
      << "</td><td>" << html_escaped(v.source) << "</td></tr>\n";
  }
  b << "</table>\n";
  if (!d.vectors.empty()) b << "<h2>Re-run its vectors</h2>\n<pre>" << html_escaped(conform_command(d, root)) << "</pre>\n";
  if (!d.eval_call.empty()) b << "<h2>Try it</h2>\n<pre>" << html_escaped(d.eval_call) << "</pre>\n";
  return page(e.id + " — fovx trace", "../", b.str());
}

std::string coverage_table(const CoverageReport& report) {
  std::ostringstream b;
  b << "<table id=\"coverage\"><tr><th>section</th><th>ids</th><th>planned</th><th>function</th><th>analytic</th>"
       "<th>property</th><th>vectors</th></tr>\n";
  for (const SectionCoverage& s : report.sections) {
    const int active = s.ids - s.planned;
    const auto of = [&](int have) { return std::to_string(have) + "/" + std::to_string(active); };
    b << "<tr><td>" << html_escaped(s.section) << "</td><td>" << s.ids << "</td><td>" << s.planned << "</td><td>" << of(s.with_function)
      << "</td><td>" << of(s.with_analytic) << "</td><td>" << of(s.with_property) << "</td><td>" << of(s.with_vectors) << "</td></tr>\n";
  }
  b << "</table>\n<p>" << report.errata << " errata, " << report.planned_errata.size()
    << " planned; traceability: " << (report.problems.empty() ? "complete" : std::to_string(report.problems.size()) + " problem(s)")
    << ".</p>\n";
  for (const std::string& p : report.problems) b << "<p class=\"missing\">" << html_escaped(p) << "</p>\n";
  return b.str();
}

// The search: an ID or a part of a title, or an equation number in any form the dissertation prints it
// ("(2.20)", "\tag{4.13}", "eq. 4.13"); ?q=… in the address searches on loading.
const char* const kSearchScript = R"js(<script>
const rows = [...document.querySelectorAll("#ids tbody tr")];
function search(query) {
  const q = query.trim();
  const number = /^[A-Za-z]+-/.test(q) ? null : (q.match(/\d+\.\d+/) || [null])[0];
  let shown = 0;
  for (const row of rows) {
    const text = (row.dataset.id + " " + row.dataset.title).toLowerCase();
    const match = q === "" || (number ? row.dataset.eq === number : text.includes(q.toLowerCase()));
    row.hidden = !match;
    shown += match;
  }
  document.getElementById("matches").textContent = q === "" ? rows.length + " entries" :
    shown + " of " + rows.length + " entries match “" + q + "”" + (number ? " (eq. " + number + ")" : "") +
    (number && shown === 0 ? ": no entry of its own; the errata may name it" : "");
}
const box = document.getElementById("q");
box.addEventListener("input", () => search(box.value));
box.value = new URLSearchParams(location.search).get("q") || "";
search(box.value);
document.body.dataset.searchReady = "yes";
</script>
)js";

std::string index_page(const std::vector<IdDossier>& dossiers, const CoverageReport& report, const TraceSources& sources) {
  std::ostringstream b;
  b << "<h1>fovx: from the dissertation's equations to the evidence</h1>\n"
    << "<p>Every spec entry with its functions, tests and conformance vectors, read from the files themselves. "
       "Built by <code>fovx trace --html DIR</code>"
    << (sources.seed_file.empty() ? "" : " with the seed " + html_escaped(sources.seed_file.filename().string())) << ".</p>\n"
    << "<h2>Coverage</h2>\n"
    << coverage_table(report)
    << "<h2>Entries</h2>\n<p><label>Search by ID, title or equation number — (2.20), \\tag{4.13}, eq. 4.13: "
       "<input id=\"q\" size=\"30\"></label> <span id=\"matches\"></span></p>\n"
    << "<table id=\"ids\"><thead><tr><th>ID</th><th>title</th><th>section</th><th>errata</th><th>traceability</th></tr></thead><tbody>\n";
  for (const IdDossier& d : dossiers) {
    const SpecEntry& e = d.entry;
    const std::string eq = e.id.rfind("EQ-", 0) == 0 ? e.id.substr(3) : "";
    b << "<tr data-id=\"" << html_escaped(e.id) << "\" data-title=\"" << html_escaped(e.title) << "\" data-eq=\"" << eq
      << "\"><td><a href=\"id/" << id_page_name(e.id) << "\">" << html_escaped(e.id) << "</a></td><td>" << html_escaped(e.title)
      << "</td><td>" << html_escaped(e.section) << "</td><td>";
    for (std::size_t k = 0; k < d.errata.size(); ++k) {
      const std::string id = erratum_id(d.errata[k]);
      b << (k ? ", " : "") << "<a href=\"errata.html#" << id << "\">" << id << "</a>";
    }
    b << "</td><td class=\"" << (d.missing.empty() ? "complete\">complete" : "missing\">missing") << "</td></tr>\n";
  }
  b << "</tbody></table>\n" << kSearchScript;
  return page("fovx trace", "", b.str());
}

std::string errata_page(const std::vector<IdDossier>& dossiers, const TraceSources& sources) {
  std::map<std::string, std::vector<std::string>> concerns;  // erratum → the IDs whose dossier lists it
  for (const IdDossier& d : dossiers) {
    for (const std::string& err : d.errata) concerns[erratum_id(err)].push_back(d.entry.id);
  }
  std::ostringstream b;
  b << "<h1>Errata: where the dissertation is wrong or vague</h1>\n<p>From <code>spec/errata.md</code>: what it prints, why "
       "that cannot stand, what fovx implements and which test pins it.</p>\n";
  for (const ErratumText& e : sources.errata) {
    b << "<section id=\"" << e.id << "\"><h2>" << html_escaped(e.id + " — " + e.title) << "</h2>\n<p>Concerns: ";
    const std::vector<std::string>& ids = concerns[e.id];
    for (std::size_t k = 0; k < ids.size(); ++k)
      b << (k ? ", " : "") << "<a href=\"id/" << id_page_name(ids[k]) << "\">" << ids[k] << "</a>";
    if (ids.empty()) b << "no spec entry by name";
    b << "</p>\n<pre>";
    for (const std::string& line : e.lines) b << html_escaped(line) << "\n";
    b << "</pre></section>\n";
  }
  return page("errata — fovx trace", "", b.str());
}

}  // namespace

std::vector<SourceLine> source_excerpt(const std::vector<std::string>& file_lines, int first_line, int max_lines) {
  const int count = static_cast<int>(file_lines.size());
  if (first_line < 1 || first_line > count) return {};
  int begin = first_line;
  while (begin > 1 && is_comment(file_lines[static_cast<std::size_t>(begin - 2)])) --begin;
  std::vector<SourceLine> excerpt;
  BraceScanner braces;
  for (int k = begin; k <= count && static_cast<int>(excerpt.size()) < max_lines && !braces.ended; ++k) {
    const std::string& line = file_lines[static_cast<std::size_t>(k - 1)];
    excerpt.push_back(SourceLine{k, line});
    if (k >= first_line && !is_comment(line)) braces.scan(line);
  }
  return excerpt;
}

SiteSummary write_trace_site(const TraceSources& sources, const fs::path& dir) {
  fs::create_directories(dir / "id");
  std::vector<IdDossier> dossiers;
  for (const SpecEntry& e : sources.spec.entries) dossiers.push_back(*id_dossier(sources, e.id));
  ExcerptCache cache;
  for (const IdDossier& d : dossiers) write_file_atomically(dir / "id" / id_page_name(d.entry.id), id_page(d, sources, cache));
  const CoverageReport report = coverage_of(sources.root);
  write_file_atomically(dir / "index.html", index_page(dossiers, report, sources));
  write_file_atomically(dir / "errata.html", errata_page(dossiers, sources));
  return SiteSummary{static_cast<int>(dossiers.size()), static_cast<int>(sources.errata.size()), static_cast<int>(report.problems.size())};
}

}  // namespace fovx::trace
