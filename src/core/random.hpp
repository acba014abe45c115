#pragma once
// A seeded random source whose sequence is the same on every platform: std::mt19937_64 is fully
// specified by the standard, while the standard distributions are not, so the conversions to
// uniform and normal numbers are written here.

#include <cstdint>
#include <random>

namespace fovx {

/// splitmix64's finaliser: consecutive inputs give unrelated 64-bit outputs (hashing, seeding).
std::uint64_t mixed_bits(std::uint64_t x);

/// A seed for one independent stream (stream, index) of a run seeded with seed, e.g. the noise of
/// scan 17: results do not depend on the order, or the thread, in which the streams are drawn.
std::uint64_t derived_seed(std::uint64_t seed, std::uint64_t stream, std::uint64_t index);

class Rng {
public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1), 53 random bits.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Standard normal by the Box–Muller transform.
  double standard_normal();

private:
  std::mt19937_64 engine_;
};

}  // namespace fovx
