// A defect of fovx's must not look like the user's mistake: bad input exits 2 with its message;
// anything else exits 3 and says it is fovx's.
#include <catch2/catch.hpp>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "fovx/cli/exit_status.hpp"
#include "fovx/conformance/json_io.hpp"
#include "fovx/core/data_error.hpp"
#include "fovx/core/file_error.hpp"
#include "fovx/core/invalid_argument.hpp"

using namespace fovx;

namespace {

int status_of(const std::exception& e, std::string& said) {
  std::ostringstream err;
  const int status = cli::reported_exit_status(e, err);
  said = err.str();
  return status;
}

}  // namespace

TEST_CASE("bad input exits 2 with its message, any other exception 3 as a defect of fovx's", "[cli]") {
  std::string said;
  CHECK(status_of(InvalidArgument("resolution", "must be > 0"), said) == 2);
  CHECK(said == "fovx: argument 'resolution': must be > 0\n");
  CHECK(status_of(FileError("scans.csv", 3, "", "is short"), said) == 2);
  CHECK(said == "fovx: scans.csv:3: is short\n");
  CHECK(status_of(conformance::ProtocolError("missing input 'x'"), said) == 2);
  CHECK(status_of(DataError("a scan outside the tree"), said) == 2);
  CHECK(status_of(std::filesystem::filesystem_error("cannot create", std::make_error_code(std::errc::permission_denied)), said) == 2);
  CHECK(status_of(std::out_of_range("vector::at"), said) == 3);
  CHECK(said == "fovx: internal error: vector::at (a defect of fovx; please report it with the command that gave it)\n");
  CHECK(status_of(std::runtime_error("anything else"), said) == 3);
  CHECK(status_of(std::logic_error("a broken invariant"), said) == 3);
}
