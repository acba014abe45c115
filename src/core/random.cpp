#include "fovx/core/random.hpp"

#include <cmath>
#include <numbers>

namespace fovx {

double Rng::standard_normal() {
  const double u1 = 1.0 - uniform01();  // in (0, 1]: the logarithm stays finite
  const double u2 = uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace fovx

namespace fovx {

std::uint64_t mixed_bits(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t derived_seed(std::uint64_t seed, std::uint64_t stream, std::uint64_t index) {
  return mixed_bits(mixed_bits(mixed_bits(seed) ^ stream) ^ index);
}

}  // namespace fovx
