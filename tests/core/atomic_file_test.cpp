// A result file is written whole or not at all: the failures the command line met (a missing
// directory, a directory in the way) are errors naming the file, and the old file stays as it was; an
// output that is no regular file (a link, a FIFO, a device) is refused, not replaced.
#include <sys/stat.h>
#include <unistd.h>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "fovx/core/atomic_file.hpp"
#include "fovx/core/file_error.hpp"

namespace {

namespace fs = std::filesystem;

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("an atomic write replaces the file whole, and a failed one changes nothing", "[core]") {
  using Catch::Contains;
  const fs::path dir = fs::temp_directory_path() / "fovx_atomic_file_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "in_the_way.json");
  const fs::path file = dir / "result.json";
  fovx::write_file_atomically(file, "first");
  fovx::write_file_atomically(file, std::string("second\0with a zero", 18));
  CHECK(bytes_of(file) == std::string("second\0with a zero", 18));
  CHECK_THROWS_WITH(fovx::write_file_atomically(dir / "missing" / "result.json", "x"), Contains("its directory does not exist"));
  CHECK_THROWS_WITH(fovx::write_file_atomically(dir / "in_the_way.json", "x"), Contains("it is a directory"));
  CHECK_THROWS_AS(fovx::write_file_atomically(dir / "missing" / "result.json", "x"), fovx::FileError);
  // The write of the new bytes fails (here its temporary file's name would pass NAME_MAX): the old file
  // stays, and no temporary file is left.
  const fs::path long_name = dir / std::string(250, 'r');
  std::ofstream(long_name) << "first";
  CHECK_THROWS_WITH(fovx::write_file_atomically(long_name, "third"), Contains("cannot be written"));
  CHECK(bytes_of(long_name) == "first");
  fs::remove_all(dir);
}

// Files staged together appear together: a failure while staging changes none of them, so that a map's
// .bt never stands beside the summary of another.
TEST_CASE("files staged together are all replaced at commit, or none when one fails to stage", "[core]") {
  const fs::path dir = fs::temp_directory_path() / "fovx_staged_files_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path map = dir / "m.bt", view = dir / std::string(250, 'v'), summary = dir / "m.json";
  for (const fs::path& f : {map, view, summary}) std::ofstream(f) << "old";
  {
    fovx::StagedFiles files;
    files.stage(map, "new map");
    // The view's temporary file cannot be made (its name would pass NAME_MAX), as a full disk fails.
    CHECK_THROWS_WITH(files.stage(view, "new view"), Catch::Contains("cannot be written"));
  }
  for (const fs::path& f : {map, view, summary}) CHECK(bytes_of(f) == "old");
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 3);
  {
    fovx::StagedFiles files;
    files.stage(map, "new map");
    files.stage(summary, "new summary");
    // Nothing replaced before the commit.
    CHECK(bytes_of(map) == "old");
    files.commit();
  }
  CHECK(bytes_of(map) == "new map");
  CHECK(bytes_of(summary) == "new summary");
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 3);
  fs::remove_all(dir);
}

TEST_CASE("a file of the user's named like a temporary file is never touched, whatever the write does", "[core]") {
  const fs::path dir = fs::temp_directory_path() / "fovx_atomic_file_partial_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "result.json.partial") << "the user's";
  // The very names this process's next temporary files would take.
  const std::string next = "result.json.partial-" + std::to_string(::getpid()) + "-";
  for (int k = 0; k < 4; ++k) std::ofstream(dir / (next + std::to_string(k))) << "the user's too";
  fovx::write_file_atomically(dir / "result.json", "new");
  fovx::write_file_atomically(dir / "result.json", "newer");
  CHECK(bytes_of(dir / "result.json") == "newer");
  CHECK(bytes_of(dir / "result.json.partial") == "the user's");
  for (int k = 0; k < 4; ++k) CHECK(bytes_of(dir / (next + std::to_string(k))) == "the user's too");
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 6);
  fs::remove_all(dir);
}

TEST_CASE("an output that is a symbolic link, a FIFO or a device is refused, never replaced by a file", "[core]") {
  using Catch::Contains;
  const fs::path dir = fs::temp_directory_path() / "fovx_atomic_file_links_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "target.json") << "the user's";
  fs::create_symlink(dir / "target.json", dir / "link.json");
  REQUIRE(mkfifo((dir / "pipe.json").c_str(), 0600) == 0);

  CHECK_THROWS_WITH(fovx::write_file_atomically(dir / "link.json", "x"), Contains("link.json") && Contains("a symbolic link"));
  CHECK_THROWS_WITH(fovx::write_file_atomically(dir / "pipe.json", "x"), Contains("pipe.json") && Contains("not a regular file"));
  CHECK_THROWS_WITH(fovx::require_replaceable_file("/dev/null"), Contains("/dev/null") && Contains("not a regular file"));
  CHECK_NOTHROW(fovx::require_replaceable_file(dir / "target.json"));
  CHECK_NOTHROW(fovx::require_replaceable_file(dir / "absent.json"));
  CHECK(fs::is_symlink(fs::symlink_status(dir / "link.json")));
  CHECK(fs::is_fifo(fs::status(dir / "pipe.json")));
  CHECK(bytes_of(dir / "target.json") == "the user's");
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 3);  // no temporary file
  fs::remove_all(dir);
}
