// A result file is written whole or not at all: the failures the command line met (a missing
// directory, a directory in the way) are errors naming the file, and the old file stays as it was.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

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
