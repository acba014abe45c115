#pragma once
// The argument a call rejects: the name in its fovx::InvalidArgument, or a marker when it accepts.

#include <string>

#include "core/invalid_argument.hpp"

namespace fovx::test {

template <typename F>
std::string rejected_argument(F f) {
  try {
    f();
  } catch (const InvalidArgument& e) {
    return e.argument();
  }
  return "(nothing rejected)";
}

}  // namespace fovx::test
