#include "fovx/trace/spec_index.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <regex>

namespace fovx::trace {
namespace {

namespace fs = std::filesystem;

const std::regex kEntryHeading(R"(^#{2,4}\s+((EQ-\d+\.\d+)|(ALG-[a-z0-9-]+))(\s|$)(\s*—\s*)?(.*)$)");
const std::regex kErratumHeading(R"(^#{2,4}\s+(ERR-\d+\.\d+)(\s|$))");
const std::regex kPlanned(R"(^Status:\s*planned\b)");
const std::regex kSpecId(R"((EQ-\d+\.\d+|ALG-[a-z0-9-]+|ERR-\d+\.\d+))");
const std::regex kErratumId(R"(ERR-\d+\.\d+)");
const std::regex kCodeCitation(R"(^\s*(///?)\s*spec:(.*)$)");
const std::regex kTestCase(R"(TEST_CASE\s*\(\s*"[^"]*"\s*,\s*"([^"]*)\")");
const std::regex kTag(R"(\[([^\]]+)\])");

std::vector<fs::path> files_under(const fs::path& dir, const std::vector<std::string>& extensions) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() && std::find(extensions.begin(), extensions.end(), ext) != extensions.end()) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

template <typename OnLine>
void for_each_line(const fs::path& file, OnLine on_line) {
  std::ifstream in(file);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) on_line(line, number);
}

std::vector<std::string> ids_in(const std::string& text, const std::regex& pattern = kSpecId) {
  std::vector<std::string> ids;
  for (std::sregex_iterator it(text.begin(), text.end(), pattern), end; it != end; ++it) ids.push_back((*it)[0]);
  return ids;
}

bool is_section_file(const fs::path& file) {
  const std::string name = file.filename().string();
  return file.extension() == ".md" && !name.empty() && std::isdigit(static_cast<unsigned char>(name[0]));
}

void read_section(const fs::path& file, SpecIndex& index) {
  const std::string section = file.stem().string();
  index.sections.push_back(section);
  bool section_planned = false;
  bool in_entry = false;
  for_each_line(file, [&](const std::string& line, int number) {
    std::smatch m;
    if (std::regex_search(line, m, kEntryHeading)) {
      index.entries.push_back(SpecEntry{m[1], section, section_planned, Location{file.string(), number}, m[6]});
      in_entry = true;
      return;
    }
    if (std::regex_search(line, kPlanned)) {
      if (in_entry)
        index.entries.back().planned = true;
      else
        section_planned = true;
      return;
    }
    for (const std::string& id : ids_in(line, kErratumId)) {
      index.errata_cited.emplace_back(id, Location{file.string(), number});
    }
  });
}

}  // namespace

std::vector<std::string> lines_of(const fs::path& file) {
  std::vector<std::string> lines;
  for_each_line(file, [&](const std::string& line, int) { lines.push_back(line); });
  return lines;
}

SpecIndex read_spec(const fs::path& spec_dir) {
  SpecIndex index;
  for (const fs::path& file : files_under(spec_dir, {".md"})) {
    if (is_section_file(file)) read_section(file, index);
  }
  std::string current;
  for_each_line(spec_dir / "errata.md", [&](const std::string& line, int) {
    std::smatch m;
    if (std::regex_search(line, m, kErratumHeading)) {
      current = m[1];
      index.errata.insert(current);
    } else if (line.rfind("## ", 0) == 0) {
      current.clear();
    } else if (!current.empty() && std::regex_search(line, kPlanned)) {
      index.planned_errata.insert(current);
    }
  });
  return index;
}

std::vector<Citation> read_code_citations(const fs::path& src_dir) {
  std::vector<Citation> citations;
  for (const fs::path& file : files_under(src_dir, {".hpp", ".cpp", ".h"})) {
    for_each_line(file, [&](const std::string& line, int number) {
      std::smatch m;
      if (!std::regex_search(line, m, kCodeCitation)) return;
      const bool doc_comment = m[1] == "///";
      for (const std::string& id : ids_in(m[2])) {
        Citation c{id, Location{file.string(), number}};
        c.implements = doc_comment;
        citations.push_back(c);
      }
    });
  }
  return citations;
}

std::vector<Citation> read_test_citations(const fs::path& tests_dir) {
  std::vector<Citation> citations;
  for (const fs::path& file : files_under(tests_dir, {".cpp"})) {
    std::ifstream in(file);
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    // A TEST_CASE's name and tags may stand on separate lines, so the whole file is searched.
    for (std::sregex_iterator it(text.begin(), text.end(), kTestCase), end; it != end; ++it) {
      const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + it->position(), '\n'));
      const std::string tags = (*it)[1];
      std::vector<std::string> names;
      for (std::sregex_iterator t(tags.begin(), tags.end(), kTag), tend; t != tend; ++t) names.push_back((*t)[1]);
      const bool analytic = std::find(names.begin(), names.end(), "analytic") != names.end();
      const bool property = std::find(names.begin(), names.end(), "property") != names.end();
      for (const std::string& name : names) {
        if (!std::regex_match(name, kSpecId)) continue;
        citations.push_back(Citation{name, Location{file.string(), line}, analytic, property});
      }
    }
  }
  return citations;
}

std::vector<Citation> read_vector_citations(const fs::path& vectors_dir) {
  std::vector<Citation> citations;
  for (const fs::path& file : files_under(vectors_dir, {".jsonl"})) {
    for_each_line(file, [&](const std::string& line, int number) {
      const nlohmann::json vector = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
      if (!vector.is_object() || !vector.contains("id") || !vector["id"].is_string()) return;
      citations.push_back(Citation{vector["id"].get<std::string>(), Location{file.string(), number}});
    });
  }
  return citations;
}

}  // namespace fovx::trace
