#include "fovx/map/map_file_check.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "fovx/core/file_error.hpp"

namespace fovx {
namespace {

namespace fs = std::filesystem;

constexpr int kTreeDepth = 16;

constexpr const char* kBtFirstLine = "# Octomap OcTree binary file";
constexpr const char* kOtFirstLine = "# Octomap OcTree file";

struct Header {
  MapFileSummary summary;
  std::uint64_t size = 0;
};

void skip_line(std::istream& in) {
  for (int c = in.get(); in.good() && c != '\n'; c = in.get()) {
  }
}

std::string first_line(std::istream& in) {
  std::string first;
  std::getline(in, first);
  return first;
}

constexpr double kMinResolution_m = 1e-6;
constexpr double kMaxResolution_m = 1e6;

// The header as OctoMap's reader takes it, after the first line: whitespace-separated keywords up to "data".
Header read_header(std::istream& in, const fs::path& file, MapFileFormat format) {
  Header h;
  h.summary.format = format;
  bool resolution = false, size = false;
  for (std::string token; in >> token;) {
    if (token == "data") {
      skip_line(in);
      if (h.summary.id != "OcTree" && h.summary.id != "1") throw FileError(file, 0, "id", "must be OcTree, not '" + h.summary.id + "'");
      // OctoMap's cell centres are floats (octomap::point3d): 2^16 cells of 1e50 m overflow them (map
      // --view met an OpenCV assertion), and cells of 1e-300 m collapse onto each other. No map has cells
      // outside a micrometre to a thousand kilometres.
      if (!resolution || !(h.summary.resolution_m >= kMinResolution_m && h.summary.resolution_m <= kMaxResolution_m)) {
        throw FileError(file, 0, "res", "must be a resolution in [1e-6, 1e6] m");
      }
      if (!size) throw FileError(file, 0, "size", "is missing");
      return h;
    }
    if (token[0] == '#') {
      skip_line(in);
    } else if (token == "id") {
      in >> h.summary.id;
    } else if (token == "res") {
      resolution = static_cast<bool>(in >> h.summary.resolution_m);
    } else if (token == "size") {
      size = static_cast<bool>(in >> h.size);
    } else {
      throw FileError(file, 0, token, "is not a keyword of an OctoMap file's header");
    }
    if (!in) throw FileError(file, 0, token, "has no readable value");
  }
  throw FileError(file, 0, "data", "the header never ends (no line 'data')");
}

// One inner node's two bytes: how many children it creates and how many of them are inner.
struct NodeBits {
  int children = 0;
  int inner = 0;
};

NodeBits bits_of(unsigned char first_four, unsigned char last_four) {
  NodeBits n;
  for (const unsigned char byte : {first_four, last_four}) {
    for (int i = 0; i < 4; ++i) {
      const int pair = (byte >> (2 * i)) & 3;
      n.children += pair != 0;
      n.inner += pair == 3;
    }
  }
  return n;
}

std::ifstream opened(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FileError(file, 0, "", "cannot be opened");
  return in;
}

struct OpenedMapFile {
  std::ifstream in;  ///< at the first byte of the data
  Header header;
};

// The file opened and read up to its data, refused unless its first line is the format's.
OpenedMapFile opened_up_to_data(const fs::path& file, MapFileFormat format) {
  OpenedMapFile f{opened(file), {}};
  const bool bt = format == MapFileFormat::bt;
  if (first_line(f.in).rfind(bt ? kBtFirstLine : kOtFirstLine, 0) != 0) {
    throw FileError(file, 1, "", bt ? "is not an OctoMap .bt file (its first line)" : "is not an OctoMap .ot file (its first line)");
  }
  f.header = read_header(f.in, file, format);
  return f;
}

void check_node_count(const fs::path& file, const Header& h, std::uint64_t nodes) {
  if (nodes != h.size) {
    throw FileError(file, 0, "size", "says " + std::to_string(h.size) + " nodes, the data hold " + std::to_string(nodes));
  }
}

std::string data_byte(std::streamoff offset) { return "byte " + std::to_string(offset); }

}  // namespace

MapFileSummary checked_bt_file(const fs::path& file) {
  auto [in, h] = opened_up_to_data(file, MapFileFormat::bt);
  if (h.size == 0) return h.summary;
  const std::streamoff data_start = in.tellg();
  // Depth first without recursion: per level, the inner children still to be read.
  std::vector<int> pending;
  std::uint64_t nodes = 1;
  std::array<char, 2> bytes{};
  do {
    const int depth = static_cast<int>(pending.size());
    if (depth >= kTreeDepth) {
      throw FileError(file, 0, "data",
                      data_byte(in.tellg() - data_start) + ": an inner node at depth " + std::to_string(depth) + " (a tree has " +
                          std::to_string(kTreeDepth) + " levels)");
    }
    if (!in.read(bytes.data(), 2)) {
      throw FileError(file, 0, "data", "ends after " + std::to_string(nodes) + " nodes, inside the tree (truncated)");
    }
    const NodeBits n = bits_of(static_cast<unsigned char>(bytes[0]), static_cast<unsigned char>(bytes[1]));
    nodes += static_cast<std::uint64_t>(n.children);
    pending.push_back(n.inner);
    while (!pending.empty() && pending.back() == 0) pending.pop_back();
    if (!pending.empty()) --pending.back();
  } while (!pending.empty());
  check_node_count(file, h, nodes);
  h.summary.nodes = nodes;
  return h.summary;
}

MapFileSummary checked_ot_file(const fs::path& file) {
  auto [in, h] = opened_up_to_data(file, MapFileFormat::ot);
  if (h.size == 0) return h.summary;
  const std::streamoff data_start = in.tellg();
  // Depth first without recursion: per level, the children still to be read.
  std::vector<int> pending;
  std::uint64_t nodes = 0;
  do {
    const int depth = static_cast<int>(pending.size());
    const std::streamoff at = in.tellg() - data_start;
    float log_odds = 0.0f;
    unsigned char children = 0;
    if (!in.read(reinterpret_cast<char*>(&log_odds), sizeof log_odds) || !in.read(reinterpret_cast<char*>(&children), 1)) {
      throw FileError(file, 0, "data", "ends after " + std::to_string(nodes) + " nodes, inside the tree (truncated)");
    }
    ++nodes;
    if (!std::isfinite(log_odds)) throw FileError(file, 0, "data", data_byte(at) + ": a node's log-odds is " + std::to_string(log_odds));
    const int child_count = std::popcount(children);
    if (child_count > 0 && depth >= kTreeDepth) {
      throw FileError(file, 0, "data",
                      data_byte(at) + ": a node at depth " + std::to_string(depth) + " has children (a tree has " +
                          std::to_string(kTreeDepth) + " levels)");
    }
    if (!pending.empty()) --pending.back();
    pending.push_back(child_count);
    while (!pending.empty() && pending.back() == 0) pending.pop_back();
  } while (!pending.empty());
  check_node_count(file, h, nodes);
  h.summary.nodes = nodes;
  return h.summary;
}

MapFileSummary checked_map_file(const fs::path& file) {
  std::ifstream in = opened(file);
  const std::string first = first_line(in);
  if (first.rfind(kBtFirstLine, 0) == 0) return checked_bt_file(file);
  if (first.rfind(kOtFirstLine, 0) == 0) return checked_ot_file(file);
  throw FileError(file, 1, "", "is not an OctoMap map file (its first line is neither OctoMap's .bt nor its .ot line)");
}

}  // namespace fovx
