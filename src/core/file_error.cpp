#include "fovx/core/file_error.hpp"

#include <sstream>

namespace fovx {

std::string file_error_message(const std::filesystem::path& file, int line, const std::string& field, const std::string& reason) {
  std::ostringstream message;
  message << file.string();
  if (line > 0) message << ":" << line;
  message << ": ";
  if (!field.empty()) message << "field '" << field << "': ";
  message << reason;
  return message.str();
}

FileError::FileError(std::filesystem::path file, int line, std::string field, const std::string& reason)
    : std::runtime_error(file_error_message(file, line, field, reason)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)),
      reason_(reason) {}

}  // namespace fovx
