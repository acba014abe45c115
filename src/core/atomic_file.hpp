#pragma once
// Writing a result file so that a failure never leaves half of it, nor a changed old one behind.

#include <filesystem>
#include <string>

namespace fovx {

/// The bytes into a temporary file beside file (file.partial), checked, then renamed over file. A
/// missing directory, a directory in the way, a full disk or a failed rename is a FileError naming file;
/// the old file is then unchanged and no temporary file is left.
void write_file_atomically(const std::filesystem::path& file, const std::string& bytes);

}  // namespace fovx
