// spec: the output contract of docs/outputs.md: results that are a directory.

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "fovx/core/file_error.hpp"
#include "fovx/core/output_lock.hpp"
#include "fovx/core/result_directory.hpp"
#include "support/temp_files.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Contains;
using fovx::test::bytes_of;
using fovx::test::TempDir;

// A run of "fovx test" whose result is the one file result.txt holding text.
void write_result(const fs::path& directory, const std::string& text) {
  fovx::write_result_directory(directory, fovx::marked_result_kind("fovx test"),
                               [&](const fs::path& staging) { std::ofstream(staging / "result.txt") << text; });
}

std::size_t entries_of(const fs::path& directory) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(directory), fs::directory_iterator{}));
}

}  // namespace

TEST_CASE("a result directory replaces only an empty directory or the same command's result", "[core]") {
  const TempDir base("fovx_result_directory_test");
  const fs::path foreign = base.path / "foreign";
  fs::create_directories(foreign);
  std::ofstream(foreign / "result.txt") << "the user's";
  CHECK_THROWS_WITH(write_result(foreign, "new"), Contains("foreign") && Contains("refusing to write into it"));
  CHECK(bytes_of(foreign / "result.txt") == "the user's");
  CHECK(entries_of(foreign) == 1);

  // Another command's result is not this one's to replace.
  const fs::path other = base.path / "other";
  fovx::write_result_directory(other, fovx::marked_result_kind("fovx other"),
                               [](const fs::path& staging) { std::ofstream(staging / "a.txt") << "a"; });
  CHECK_THROWS_WITH(write_result(other, "new"), Contains("fovx test"));
  CHECK(bytes_of(other / "a.txt") == "a");

  // A symbolic link is not a directory fovx made, even if it leads to one.
  fs::create_directory_symlink(other, base.path / "link");
  CHECK_THROWS_WITH(write_result(base.path / "link", "new"), Contains("is a symbolic link"));
  CHECK(bytes_of(other / "a.txt") == "a");

  // The marker names the run's entries; the user's files added later are kept by the next run, the last
  // run's own files that the new run does not write are gone.
  const fs::path result = base.path / "result";
  fovx::write_result_directory(result, fovx::marked_result_kind("fovx test"), [](const fs::path& staging) {
    std::ofstream(staging / "result.txt") << "first";
    std::ofstream(staging / "only_first.txt") << "x";
  });
  std::ifstream marker_in(result / ".fovx-result.json");
  const nlohmann::json marker = nlohmann::json::parse(marker_in);
  CHECK(marker["command"] == "fovx test");
  CHECK(marker["complete"] == true);
  CHECK(marker["entries"] == nlohmann::json::array({".fovx-result.json", "only_first.txt", "result.txt"}));
  std::ofstream(result / "notes.txt") << "the user's";
  write_result(result, "second");
  CHECK(bytes_of(result / "result.txt") == "second");
  CHECK(bytes_of(result / "notes.txt") == "the user's");
  CHECK_FALSE(fs::exists(result / "only_first.txt"));
  CHECK(entries_of(result) == 3);
  CHECK(entries_of(base.path) == 4);  // foreign, other, link, result: no staging, lock or old directory left
}

TEST_CASE("a failed or concurrent run leaves the old result whole, and a killed swap is finished without loss", "[core]") {
  const TempDir base("fovx_result_directory_faults_test");
  const fs::path result = base.path / "result";
  write_result(result, "old");

  const auto failing = [](const fs::path& staging) {
    std::ofstream(staging / "result.txt") << "half";
    throw std::runtime_error("the disk is full");
  };
  CHECK_THROWS_WITH(fovx::write_result_directory(result, fovx::marked_result_kind("fovx test"), failing), "the disk is full");
  CHECK(bytes_of(result / "result.txt") == "old");
  CHECK(entries_of(base.path) == 1);

  {
    const fovx::OutputLock other_run(base.path / ".result.fovx-lock", result);
    CHECK_THROWS_WITH(write_result(result, "second"), Contains("is being written by another fovx run"));
  }
  CHECK(bytes_of(result / "result.txt") == "old");

  // Killed between its two renames: the old directory lies aside with a file of the user's, the new
  // result is complete in the staging directory. The next run finishes the swap and keeps the file.
  std::ofstream(result / "notes.txt") << "the user's";
  fs::rename(result, base.path / ".result.fovx-replaced");
  fs::create_directories(base.path / ".result.fovx-partial");
  fs::copy_file(base.path / ".result.fovx-replaced" / ".fovx-result.json", base.path / ".result.fovx-partial" / ".fovx-result.json");
  std::ofstream(base.path / ".result.fovx-partial" / "result.txt") << "staged";
  write_result(result, "third");
  CHECK(bytes_of(result / "result.txt") == "third");
  CHECK(bytes_of(result / "notes.txt") == "the user's");
  CHECK(entries_of(base.path) == 1);

  // Killed after the first rename with nothing staged: the old directory returns, then is replaced.
  fs::rename(result, base.path / ".result.fovx-replaced");
  write_result(result, "fourth");
  CHECK(bytes_of(result / "result.txt") == "fourth");
  CHECK(bytes_of(result / "notes.txt") == "the user's");
  CHECK(entries_of(base.path) == 1);
}

TEST_CASE("a result written in place is marked incomplete until it ends and leaves the user's entries out", "[core]") {
  const TempDir base("fovx_result_in_place_test");
  const fs::path foreign = base.path / "foreign";
  fs::create_directories(foreign);
  std::ofstream(foreign / "report.html") << "the user's";
  CHECK_THROWS_WITH(fovx::ResultInPlace(foreign, "fovx test"), Contains("refusing to write into it"));
  CHECK(entries_of(foreign) == 1);

  const fs::path result = base.path / "result";
  const auto marker_of = [&] {
    std::ifstream in(result / ".fovx-result.json");
    return nlohmann::json::parse(in);
  };
  {
    fovx::ResultInPlace run(result, "fovx test");
    CHECK(marker_of()["complete"] == false);
    CHECK_FALSE(run.made_before("report.html"));
    CHECK_THROWS_WITH(fovx::ResultInPlace(result, "fovx test"), Contains("is being written by another fovx run"));
    std::ofstream(result / "report.html") << "made";
    run.complete();
  }
  CHECK(marker_of()["complete"] == true);
  std::ofstream(result / "notes.txt") << "the user's";
  {
    fovx::ResultInPlace killed(result, "fovx test");
    CHECK(killed.made_before("report.html"));
    CHECK_FALSE(killed.made_before("notes.txt"));
  }
  // A run killed before it completed left an incomplete marker: still a fovx result, replaceable.
  CHECK(marker_of()["complete"] == false);
  fovx::ResultInPlace next(result, "fovx test");
  next.complete();
  CHECK(marker_of()["entries"] == nlohmann::json::array({".fovx-result.json", "report.html"}));
}
