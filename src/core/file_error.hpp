#pragma once
// The error type for bad input files: it names the file, the line (0 when the whole file is meant) and
// the field, so that a person can go straight to the place and fix it.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace fovx {

class FileError : public std::runtime_error {
public:
  FileError(std::filesystem::path file, int line, std::string field, const std::string& reason);
  const std::filesystem::path& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }
  const std::string& field() const noexcept { return field_; }
  /// What is wrong with it: what() without the place.
  const std::string& reason() const noexcept { return reason_; }

private:
  std::filesystem::path file_;
  int line_;
  std::string field_;
  std::string reason_;
};

/// "file:line: field 'x': reason", the one-line form every reader and the CLI print.
std::string file_error_message(const std::filesystem::path& file, int line, const std::string& field, const std::string& reason);

}  // namespace fovx
