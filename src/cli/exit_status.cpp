#include "fovx/cli/exit_status.hpp"

#include <filesystem>
#include <ostream>

#include "fovx/conformance/json_io.hpp"
#include "fovx/core/data_error.hpp"
#include "fovx/core/file_error.hpp"
#include "fovx/core/invalid_argument.hpp"

namespace fovx::cli {

bool is_input_error(const std::exception& e) {
  return dynamic_cast<const InvalidArgument*>(&e) || dynamic_cast<const FileError*>(&e) ||
         dynamic_cast<const conformance::ProtocolError*>(&e) || dynamic_cast<const DataError*>(&e) ||
         dynamic_cast<const std::filesystem::filesystem_error*>(&e);
}

int reported_exit_status(const std::exception& e, std::ostream& err) {
  if (is_input_error(e)) {
    err << "fovx: " << e.what() << "\n";
    return 2;
  }
  err << "fovx: internal error: " << e.what() << " (a defect of fovx; please report it with the command that gave it)\n";
  return 3;
}

}  // namespace fovx::cli
