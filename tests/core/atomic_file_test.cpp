// A result file is written whole or not at all: the failures the command line met (a missing
// directory, a directory in the way) are errors naming the file, and the old file stays as it was; an
// output that is no regular file (a link, a FIFO, a device) is refused, not replaced.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#include "core/atomic_file.hpp"
#include "core/file_error.hpp"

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
  // The write of the new bytes fails (here its temporary file's place is taken): the old file stays.
  fs::create_directories(dir / "result.json.partial" / "occupied");
  CHECK_THROWS_WITH(fovx::write_file_atomically(file, "third"), Contains("cannot be written"));
  CHECK(bytes_of(file) == std::string("second\0with a zero", 18));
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
  CHECK_FALSE(fs::exists(dir / "link.json.partial"));
  fs::remove_all(dir);
}
