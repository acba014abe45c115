#pragma once
// The one error type for bad input to a library function: it names the argument so that the
// CLI, the conformance runner and a reviewer see which input was wrong, not only that one was.

#include <stdexcept>
#include <string>

namespace fovx {

class InvalidArgument : public std::invalid_argument {
public:
  InvalidArgument(std::string argument, const std::string& reason);
  const std::string& argument() const noexcept { return argument_; }
  /// What is wrong with it: what() without the argument's name.
  const std::string& reason() const noexcept { return reason_; }

private:
  std::string argument_;
  std::string reason_;
};

}  // namespace fovx
