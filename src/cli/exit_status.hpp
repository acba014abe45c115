#pragma once
// The exit status of a command that ended in an exception (docs/architecture.md): bad input exits 2, any
// other exception is a defect of fovx's and exits 3, so that it never passes for the user's mistake.

#include <exception>
#include <iosfwd>

namespace fovx::cli {

/// Whether e is bad input: an InvalidArgument, a FileError, a ProtocolError, a DataError or an error of
/// the file system the user gave (std::filesystem::filesystem_error). The fuzz targets accept the first
/// three kinds only.
bool is_input_error(const std::exception& e);

/// Writes the one-line message of e to err and returns 2 for bad input, 3 otherwise.
int reported_exit_status(const std::exception& e, std::ostream& err);

}  // namespace fovx::cli
