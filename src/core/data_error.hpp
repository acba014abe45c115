#pragma once
// Bad input data that no reader's row check can report: a dataset whose scans are each well formed but
// whose rays leave the map's OcTree (their time lies far from the navigation solutions'). It is not a
// FileError, which the dataset reader takes for a malformed row and reads on past; the CLI reports it,
// like every input error, with exit status 2 (docs/architecture.md).

#include <stdexcept>
#include <string>

namespace fovx {

class DataError : public std::runtime_error {
public:
  explicit DataError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace fovx
