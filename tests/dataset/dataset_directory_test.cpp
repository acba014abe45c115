// A dataset directory is rewritten by one run at a time, and a run killed during its swap leaves
// nothing of the user's behind that the next run deletes (docs/simulator.md).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "fovx/core/file_error.hpp"
#include "fovx/dataset/dataset_directory.hpp"
#include "support/temp_files.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Contains;
using fovx::test::bytes_of;
using fovx::test::TempDir;

// The smallest thing the directory code takes for a fovx dataset: its manifest, and a laser/ part.
void write_dataset(const fs::path& directory, const std::string& name) {
  fs::create_directories(directory / "laser");
  std::ofstream(directory / "manifest.json") << R"({"format": "fovx-dataset", "name": ")" << name << "\"}\n";
  std::ofstream(directory / "laser" / "scans.csv") << name << "\n";
}

std::string dataset_name(const fs::path& directory) { return bytes_of(directory / "laser" / "scans.csv"); }

}  // namespace

TEST_CASE("a second run into a dataset being written stops at once and leaves the first run's result whole", "[dataset][analytic]") {
  const TempDir dir("fovx_dataset_directory_test_lock");
  const fs::path target = dir.path / "data";
  std::string second;
  fovx::dataset::write_dataset_directory(target, [&](const fs::path& staging) {
    write_dataset(staging, "first");
    try {
      fovx::dataset::write_dataset_directory(target, [](const fs::path& s) { write_dataset(s, "second"); });
    } catch (const fovx::FileError& e) {
      second = e.what();
    }
  });
  CHECK_THAT(second, Contains("data") && Contains("is being written by another fovx run"));
  CHECK(dataset_name(target) == "first\n");
  // The lock is gone with its run: a third run writes.
  CHECK_FALSE(fs::exists(dir.path / ".data.fovx-lock"));
  fovx::dataset::write_dataset_directory(target, [](const fs::path& s) { write_dataset(s, "third"); });
  CHECK(dataset_name(target) == "third\n");
}

TEST_CASE("a lock file that a killed run left holds no lock", "[dataset][analytic]") {
  const TempDir dir("fovx_dataset_directory_test_stale_lock");
  std::ofstream(dir.path / ".data.fovx-lock") << "";
  fovx::dataset::write_dataset_directory(dir.path / "data", [](const fs::path& s) { write_dataset(s, "new"); });
  CHECK(dataset_name(dir.path / "data") == "new\n");
  CHECK_FALSE(fs::exists(dir.path / ".data.fovx-lock"));
}

TEST_CASE("a swap that a kill interrupted is finished by the next run, and the user's files come back", "[dataset][analytic]") {
  const TempDir dir("fovx_dataset_directory_test_interrupted");
  const fs::path target = dir.path / "data";
  const fs::path replaced = dir.path / ".data.fovx-replaced";
  const fs::path staging = dir.path / ".data.fovx-partial";

  SECTION("killed after the old directory moved aside, before the staged one moved in: the staged one takes the place") {
    write_dataset(replaced, "old");
    std::ofstream(replaced / "notes.txt") << "the user's";
    write_dataset(staging, "staged");  // complete: its partial marker is removed before the swap
    fovx::dataset::write_dataset_directory(target, [](const fs::path& s) { write_dataset(s, "new"); });
  }
  SECTION("killed after the old directory moved aside, with nothing staged: the old one returns first") {
    write_dataset(replaced, "old");
    std::ofstream(replaced / "notes.txt") << "the user's";
    fovx::dataset::write_dataset_directory(target, [](const fs::path& s) { write_dataset(s, "new"); });
  }
  SECTION("killed while the old directory's other files moved into the new one") {
    write_dataset(target, "staged");
    write_dataset(replaced, "old");
    std::ofstream(replaced / "notes.txt") << "the user's";
    fovx::dataset::write_dataset_directory(target, [](const fs::path& s) { write_dataset(s, "new"); });
  }
  CHECK(dataset_name(target) == "new\n");
  CHECK(bytes_of(target / "notes.txt") == "the user's");
  CHECK_FALSE(fs::exists(replaced));
  CHECK_FALSE(fs::exists(staging));
}

TEST_CASE("a file of the user's whose name the new dataset has taken stays where the killed run put it, named", "[dataset][analytic]") {
  const TempDir dir("fovx_dataset_directory_test_taken");
  const fs::path target = dir.path / "data";
  const fs::path replaced = dir.path / ".data.fovx-replaced";
  write_dataset(target, "staged");
  std::ofstream(target / "notes.txt") << "moved already";
  write_dataset(replaced, "old");
  std::ofstream(replaced / "notes.txt") << "the user's other";
  CHECK_THROWS_WITH(fovx::dataset::write_dataset_directory(target, [](const fs::path& s) { write_dataset(s, "new"); }),
                    Contains("notes.txt") && Contains("it is kept here"));
  CHECK(bytes_of(replaced / "notes.txt") == "the user's other");
  CHECK(dataset_name(target) == "staged\n");
}
