#pragma once
// The argument a call rejects: the name in its fovx::InvalidArgument, or a marker when it accepts.

#include <string>

#include "fovx/core/invalid_argument.hpp"

namespace fovx::test {

/// What read takes from the call's InvalidArgument, or a marker when the call accepts.
template <typename F, typename Read>
std::string read_rejection(F f, Read read) {
  try {
    f();
  } catch (const InvalidArgument& e) {
    return read(e);
  }
  return "(nothing rejected)";
}

template <typename F>
std::string rejected_argument(F f) {
  return read_rejection(f, [](const InvalidArgument& e) { return e.argument(); });
}

/// The whole message of the rejection ("argument 'x': reason").
template <typename F>
std::string rejection_message(F f) {
  return read_rejection(f, [](const InvalidArgument& e) { return std::string(e.what()); });
}

}  // namespace fovx::test
