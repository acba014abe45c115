#include "fovx/core/invalid_argument.hpp"

namespace fovx {

InvalidArgument::InvalidArgument(std::string argument, const std::string& reason)
    : std::invalid_argument("argument '" + argument + "': " + reason), argument_(std::move(argument)), reason_(reason) {}

}  // namespace fovx
