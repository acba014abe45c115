#pragma once
// One self-contained HTML page: sections of text, tables, pictures (embedded as data: URIs, so the page
// travels alone) and the commands that reproduce them.

#include <string>
#include <vector>

namespace fovx::report {

struct ReportTable {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

struct ReportImage {
  std::string caption;
  std::vector<unsigned char> png;  ///< the PNG file's bytes
};

struct ReportSection {
  std::string title;
  std::vector<std::string> paragraphs;
  std::vector<ReportTable> tables;
  std::vector<ReportImage> images;
  std::vector<std::string> commands;  ///< shell commands that reproduce the section
};

struct Report {
  std::string title;
  std::vector<std::string> paragraphs;
  std::vector<ReportSection> sections;
};

/// RFC 4648 base64 with padding.
std::string base64_encoded(const std::vector<unsigned char>& bytes);

/// Text with &, <, >, " and ' escaped for HTML.
std::string html_escaped(const std::string& text);

/// The page. A table row with another number of cells than its header is an InvalidArgument naming the
/// table's caption.
std::string report_html(const Report& report);

}  // namespace fovx::report
