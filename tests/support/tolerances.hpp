#pragma once
// The tolerance of analytic checks whose expected value is a few floating-point operations from the
// computed one. Catch's default Approx allows 100 float epsilons (1.2e-5 relative), which would pass
// a constant wrong in its fifth digit; a handful of double operations stays within 1e-12 relative
// (thousands of ulps to spare), and 1e-14 absolute lets exact zeros compare.

#include <catch2/catch.hpp>

namespace fovx::test {

inline Catch::Detail::Approx near_exact(double expected) { return Catch::Detail::Approx(expected).epsilon(1e-12).margin(1e-14); }

}  // namespace fovx::test
