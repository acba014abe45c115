#pragma once
// Errors named after the caller's inputs: a function that rejects a quantity it was handed knows only
// its own parameter's name, the caller knows which of its inputs that quantity came from.

#include <algorithm>
#include <initializer_list>
#include <string>
#include <string_view>

#include "fovx/core/invalid_argument.hpp"

namespace fovx {

/// Runs body and returns what it returns. An InvalidArgument that body throws under one of the names
/// `from` is thrown again under `to`, with `inputs` (what the quantity is made of) after its reason;
/// any other error passes unchanged.
template <typename Body>
auto with_inputs_named(std::initializer_list<std::string_view> from, std::string_view to, std::string_view inputs, Body&& body)
    -> decltype(body()) {
  try {
    return body();
  } catch (const InvalidArgument& e) {
    if (std::find(from.begin(), from.end(), e.argument()) == from.end()) throw;
    throw InvalidArgument(std::string(to), e.reason() + " (" + std::string(inputs) + ")");
  }
}

}  // namespace fovx
