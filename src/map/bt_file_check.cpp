#include "map/bt_file_check.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/file_error.hpp"

namespace fovx {
namespace {

namespace fs = std::filesystem;

constexpr int kTreeDepth = 16;

struct Header {
  BtFileSummary summary;
  std::uint64_t size = 0;
};

void skip_line(std::istream& in) {
  for (int c = in.get(); in.good() && c != '\n'; c = in.get()) {
  }
}

// The header as OctoMap's reader takes it: whitespace-separated keywords up to "data".
Header read_header(std::istream& in, const fs::path& file) {
  std::string first;
  std::getline(in, first);
  if (first.rfind("# Octomap OcTree binary file", 0) != 0) throw FileError(file, 1, "", "is not an OctoMap .bt file (its first line)");
  Header h;
  bool resolution = false, size = false;
  for (std::string token; in >> token;) {
    if (token == "data") {
      skip_line(in);
      if (h.summary.id != "OcTree" && h.summary.id != "1") throw FileError(file, 0, "id", "must be OcTree, not '" + h.summary.id + "'");
      if (!resolution || !std::isfinite(h.summary.resolution_m) || h.summary.resolution_m <= 0.0) {
        throw FileError(file, 0, "res", "must be a finite resolution > 0 m");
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
      throw FileError(file, 0, token, "is not a keyword of a .bt header");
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

}  // namespace

BtFileSummary checked_bt_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FileError(file, 0, "", "cannot be opened");
  Header h = read_header(in, file);
  if (h.size == 0) return h.summary;
  const std::streamoff data_start = in.tellg();
  // Depth first without recursion: per level, the inner children still to be read.
  std::vector<int> pending;
  std::uint64_t nodes = 1;
  std::array<char, 2> bytes{};
  do {
    const int depth = static_cast<int>(pending.size());
    if (depth >= kTreeDepth) {
      throw FileError(file, 0, "data", "byte " + std::to_string(in.tellg() - data_start) + ": an inner node at depth " +
                                           std::to_string(depth) + " (a tree has " + std::to_string(kTreeDepth) + " levels)");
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
  if (nodes != h.size) {
    throw FileError(file, 0, "size", "says " + std::to_string(h.size) + " nodes, the data hold " + std::to_string(nodes));
  }
  h.summary.nodes = nodes;
  return h.summary;
}

}  // namespace fovx
