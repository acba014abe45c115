// The .bt check that stands before OctoMap's recursive reader: files OctoMap writes pass with their
// node count, and each way a file can lie about its tree is refused by name.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <octomap/OcTree.h>
#include <sstream>

#include "core/file_error.hpp"
#include "map/bt_file_check.hpp"
#include "map/map_view.hpp"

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

// A small tree as OctoMap writes it.
std::string written_tree(octomap::OcTree& tree) {
  tree.updateNode(octomap::point3d(1.0f, 2.0f, -0.5f), true);
  tree.updateNode(octomap::point3d(-3.0f, 0.2f, 4.0f), false);
  tree.updateNode(octomap::point3d(7.0f, -7.0f, 0.0f), true);
  std::ostringstream out;
  tree.writeBinary(out);
  return out.str();
}

}  // namespace

TEST_CASE("a .bt file written by OctoMap passes with its resolution and node count", "[map]") {
  octomap::OcTree tree(0.5);
  const fs::path file = temp_file("good", written_tree(tree));
  const fovx::BtFileSummary s = fovx::checked_bt_file(file);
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
  CHECK_THROWS_WITH(fovx::checked_bt_file(temp_file("zero_res", header("1", "0") + data)), Contains("finite resolution > 0"));
  CHECK_THROWS_WITH(fovx::checked_bt_file(temp_file("id", "# Octomap OcTree binary file\nid ColorOcTree\nsize 1\nres 1\ndata\n")),
                    Contains("must be OcTree"));
  CHECK_THROWS_WITH(fovx::checked_bt_file(temp_file("text", "hello\n")), Contains("is not an OctoMap .bt file"));
  CHECK_THROWS_WITH(fovx::checked_bt_file(temp_file("no_data", "# Octomap OcTree binary file\nid OcTree\nsize 1\n")),
                    Contains("no line 'data'"));
  CHECK_THROWS_AS(fovx::checked_bt_file(fs::temp_directory_path() / "fovx_bt_check_missing.bt"), fovx::FileError);
}

TEST_CASE("the views of a map with two cells 60 km apart stay within 900 pixels a side", "[map]") {
  octomap::OcTree tree(1.0);
  tree.updateNode(octomap::point3d(-30000.0f, -30000.0f, 0.0f), true);
  tree.updateNode(octomap::point3d(30000.0f, 30000.0f, -30000.0f), true);
  const cv::Mat views = fovx::occupancy_views(tree);
  CHECK(views.cols <= 1000);
  CHECK(views.rows <= 2000);
}
