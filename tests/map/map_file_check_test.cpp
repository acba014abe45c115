// The .bt and .ot checks that stand before OctoMap's recursive readers: files OctoMap writes pass with their
// node count, and each way a file can lie about its tree is refused by name.
#include <octomap/OcTree.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "fovx/core/file_error.hpp"
#include "fovx/io/map_file_reader.hpp"
#include "fovx/map/map_file_check.hpp"

namespace {

namespace fs = std::filesystem;

fs::path temp_file(const std::string& name, const std::string& bytes) {
  const fs::path file = fs::temp_directory_path() / ("fovx_bt_check_" + name + ".bt");
  std::ofstream(file, std::ios::binary) << bytes;
  return file;
}

std::string header(const std::string& size, const std::string& res = "0.5") {
  return "# Octomap OcTree binary file\nid OcTree\nsize " + size + "\nres " + res + "\ndata\n";
}

void small_tree(octomap::OcTree& tree) {
  tree.updateNode(octomap::point3d(1.0f, 2.0f, -0.5f), true);
  tree.updateNode(octomap::point3d(-3.0f, 0.2f, 4.0f), false);
  tree.updateNode(octomap::point3d(7.0f, -7.0f, 0.0f), true);
  tree.updateNode(octomap::point3d(7.0f, -7.0f, 0.0f), true);
}

// A small tree as OctoMap writes it as .bt.
std::string written_tree(octomap::OcTree& tree) {
  small_tree(tree);
  std::ostringstream out;
  tree.writeBinary(out);
  return out.str();
}

// The same as .ot, with every node's log-odds.
std::string written_full_tree(octomap::OcTree& tree) {
  small_tree(tree);
  std::ostringstream out;
  tree.write(out);
  return out.str();
}

std::string ot_header(const std::string& size) { return "# Octomap OcTree file\nid OcTree\nsize " + size + "\nres 0.5\ndata\n"; }

// One .ot node: its log-odds and the bits of the children that follow it.
std::string ot_node(float log_odds, unsigned char children) {
  std::string bytes(reinterpret_cast<const char*>(&log_odds), sizeof log_odds);
  return bytes + static_cast<char>(children);
}

}  // namespace

TEST_CASE("a .bt file written by OctoMap passes with its resolution and node count", "[map]") {
  octomap::OcTree tree(0.5);
  const fs::path file = temp_file("good", written_tree(tree));
  const fovx::MapFileSummary s = fovx::checked_bt_file(file);
  CHECK(s.id == "OcTree");
  CHECK(s.resolution_m == 0.5);
  CHECK(s.nodes == tree.size());
  CHECK(fovx::checked_bt_file(temp_file("empty", header("0"))).nodes == 0);
}

TEST_CASE("a .bt file is refused when its tree is deeper than 16 levels, truncated or miscounted", "[map]") {
  using Catch::Contains;
  // A chain of inner nodes, each with its first child inner: OctoMap's reader would recurse 100 000 deep.
  std::string chain;
  for (int k = 0; k < 100000; ++k) chain += std::string("\x03\x00", 2);
  CHECK_THROWS_WITH(fovx::checked_bt_file(temp_file("deep", header("100001") + chain)), Contains("an inner node at depth 16"));
  octomap::OcTree tree(0.5);
  const std::string good = written_tree(tree);
  CHECK_THROWS_WITH(fovx::checked_bt_file(temp_file("truncated", good.substr(0, good.size() - 3))), Contains("(truncated)"));
  const std::string data = good.substr(good.find("data\n") + 5);
  CHECK_THROWS_WITH(fovx::checked_bt_file(temp_file("count", header("7") + data)), Contains("says 7 nodes, the data hold"));
  CHECK_THROWS_WITH(fovx::checked_bt_file(temp_file("res", header("1", "nan") + data)), Contains("res"));
  CHECK_THROWS_WITH(fovx::checked_bt_file(temp_file("zero_res", header("1", "0") + data)),
                    Contains("must be a resolution in [1e-6, 1e6] m"));
  // 2^16 cells of 1e50 m overflow OctoMap's float cell centres (map --view met an OpenCV assertion).
  CHECK_THROWS_WITH(fovx::checked_bt_file(temp_file("huge_res", header("1", "1e50") + data)),
                    Contains("must be a resolution in [1e-6, 1e6] m"));
  std::string micro = good;
  const std::size_t res = micro.find("res ");
  micro.replace(res, micro.find('\n', res) - res, "res 1e-6");
  CHECK_NOTHROW(fovx::checked_bt_file(temp_file("micro_res", micro)));
  CHECK_THROWS_WITH(fovx::checked_bt_file(temp_file("id", "# Octomap OcTree binary file\nid ColorOcTree\nsize 1\nres 1\ndata\n")),
                    Contains("must be OcTree"));
  CHECK_THROWS_WITH(fovx::checked_bt_file(temp_file("text", "hello\n")), Contains("is not an OctoMap .bt file"));
  CHECK_THROWS_WITH(fovx::checked_bt_file(temp_file("no_data", "# Octomap OcTree binary file\nid OcTree\nsize 1\n")),
                    Contains("no line 'data'"));
  CHECK_THROWS_AS(fovx::checked_bt_file(fs::temp_directory_path() / "fovx_bt_check_missing.bt"), fovx::FileError);
}

TEST_CASE("a .ot file written by OctoMap passes with its node count and reads back with every log-odds", "[map]") {
  octomap::OcTree tree(0.5);
  const fs::path file = temp_file("good_ot", written_full_tree(tree));
  const fovx::MapFileSummary s = fovx::checked_map_file(file);
  CHECK(s.format == fovx::MapFileFormat::ot);
  CHECK(s.resolution_m == 0.5);
  CHECK(s.nodes == tree.size());
  const fovx::MapFile read = fovx::read_map_file(file);
  REQUIRE(read.has_probabilities());
  std::size_t leaves = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it, ++leaves) {
    const octomap::OcTreeNode* node = read.tree->search(it.getKey(), it.getDepth());
    REQUIRE(node != nullptr);
    CHECK(node->getLogOdds() == it->getLogOdds());
  }
  CHECK(read.tree->getNumLeafNodes() == leaves);
  CHECK(fovx::checked_map_file(temp_file("good_bt", written_tree(tree))).format == fovx::MapFileFormat::bt);
  CHECK_FALSE(fovx::read_map_file(temp_file("good_bt", written_tree(tree))).has_probabilities());
}

TEST_CASE("a .ot file is refused when a value is not finite, its tree is deeper than 16 levels, truncated or miscounted", "[map]") {
  using Catch::Contains;
  CHECK_THROWS_WITH(fovx::checked_ot_file(temp_file("nan", ot_header("2") + ot_node(0.0f, 1) + ot_node(NAN, 0))),
                    Contains("byte 5: a node's log-odds is nan"));
  CHECK_THROWS_WITH(fovx::checked_ot_file(temp_file("inf", ot_header("1") + ot_node(-INFINITY, 0))),
                    Contains("byte 0: a node's log-odds is -inf"));
  // Root and 16 levels below it are a whole tree; a 17th level is not.
  std::string chain;
  for (int k = 0; k <= 16; ++k) chain += ot_node(1.0f, 1);
  CHECK_THROWS_WITH(fovx::checked_ot_file(temp_file("deep", ot_header("18") + chain + ot_node(1.0f, 0))),
                    Contains("byte 80: a node at depth 16 has children"));
  std::string whole;
  for (int k = 0; k < 16; ++k) whole += ot_node(1.0f, 0x80);
  CHECK(fovx::checked_ot_file(temp_file("whole", ot_header("17") + whole + ot_node(1.0f, 0))).nodes == 17);
  octomap::OcTree tree(0.5);
  const std::string good = written_full_tree(tree);
  CHECK_THROWS_WITH(fovx::checked_ot_file(temp_file("truncated_ot", good.substr(0, good.size() - 2))), Contains("(truncated)"));
  const std::string data = good.substr(good.find("data\n") + 5);
  CHECK_THROWS_WITH(fovx::checked_ot_file(temp_file("count_ot", ot_header("7") + data)), Contains("says 7 nodes, the data hold"));
  CHECK_THROWS_WITH(fovx::checked_ot_file(temp_file("bt_as_ot", written_tree(tree))), Contains("is not an OctoMap .ot file"));
  CHECK_THROWS_WITH(fovx::checked_map_file(temp_file("neither", "hello\n")), Contains("is not an OctoMap map file"));
}
