#pragma once
// Indices: bins, pixels, beams and frames count in int (as OpenCV and the dataset do), the standard
// containers in std::size_t. to_index says where an int that is known to be non-negative indexes one.

#include <cstddef>

namespace fovx {

constexpr std::size_t to_index(int i) { return static_cast<std::size_t>(i); }
constexpr std::size_t to_index(long long i) { return static_cast<std::size_t>(i); }

}  // namespace fovx
