#include "fovx/report/html_report.hpp"

#include <sstream>

#include "fovx/core/invalid_argument.hpp"

namespace fovx::report {
namespace {

constexpr const char* kStyle =
    "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222;line-height:1.4}"
    "h1{font-size:1.6em}h2{font-size:1.25em;border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}"
    "table{border-collapse:collapse;margin:1em 0}th,td{border:1px solid #bbb;padding:.25em .6em;text-align:left}"
    "th{background:#eee}td.num{text-align:right;font-variant-numeric:tabular-nums}caption{text-align:left;font-weight:bold;padding:.3em 0}"
    "figure{margin:1em 0}img{max-width:100%;border:1px solid #ddd}figcaption{font-size:.9em;color:#555}"
    "pre{background:#f5f5f5;padding:.6em;overflow-x:auto}";

bool looks_numeric(const std::string& cell) { return !cell.empty() && cell.find_first_not_of("0123456789.,-+e%×/ ") == std::string::npos; }

void table_html(std::ostream& out, const ReportTable& t) {
  out << "<table>\n<caption>" << html_escaped(t.caption) << "</caption>\n<tr>";
  for (const std::string& h : t.header) out << "<th>" << html_escaped(h) << "</th>";
  out << "</tr>\n";
  for (const auto& row : t.rows) {
    if (row.size() != t.header.size()) throw InvalidArgument("table", "'" + t.caption + "' has a row of another width than its header");
    out << "<tr>";
    for (const std::string& cell : row) out << (looks_numeric(cell) ? "<td class=\"num\">" : "<td>") << html_escaped(cell) << "</td>";
    out << "</tr>\n";
  }
  out << "</table>\n";
}

void section_html(std::ostream& out, const ReportSection& s) {
  out << "<section>\n<h2>" << html_escaped(s.title) << "</h2>\n";
  for (const std::string& p : s.paragraphs) out << "<p>" << html_escaped(p) << "</p>\n";
  for (const ReportTable& t : s.tables) table_html(out, t);
  for (const ReportImage& image : s.images) {
    out << "<figure><img alt=\"" << html_escaped(image.caption) << "\" src=\"data:image/png;base64," << base64_encoded(image.png)
        << "\"><figcaption>" << html_escaped(image.caption) << "</figcaption></figure>\n";
  }
  if (!s.commands.empty()) {
    out << "<p>Reproduce with:</p>\n<pre>";
    for (const std::string& c : s.commands) out << html_escaped(c) << "\n";
    out << "</pre>\n";
  }
  out << "</section>\n";
}

}  // namespace

std::string base64_encoded(const std::vector<unsigned char>& bytes) {
  static const char* const digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t left = bytes.size() - i;
    const unsigned v = (static_cast<unsigned>(bytes[i]) << 16) | (left > 1 ? static_cast<unsigned>(bytes[i + 1]) << 8 : 0u) |
                       (left > 2 ? static_cast<unsigned>(bytes[i + 2]) : 0u);
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    out += left > 1 ? digits[(v >> 6) & 63] : '=';
    out += left > 2 ? digits[v & 63] : '=';
  }
  return out;
}

std::string html_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string report_html(const Report& report) {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escaped(report.title)
      << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n<h1>" << html_escaped(report.title) << "</h1>\n";
  for (const std::string& p : report.paragraphs) out << "<p>" << html_escaped(p) << "</p>\n";
  for (const ReportSection& s : report.sections) section_html(out, s);
  out << "</body>\n</html>\n";
  return out.str();
}

}  // namespace fovx::report
