// The simulator's worker pool: every index once, whatever the number of threads asked for.
#include <catch2/catch.hpp>
#include <vector>

#include "fovx/sim/parallel_for.hpp"

TEST_CASE("parallel_for runs every index once, also when asked for a million threads", "[sim]") {
  for (const unsigned threads : {0u, 1u, 3u, 1000000u}) {
    INFO(threads);
    std::vector<int> runs(10, 0);
    fovx::sim::parallel_for(10, threads, [&](int i) { ++runs[static_cast<std::size_t>(i)]; });
    CHECK(runs == std::vector<int>(10, 1));
  }
}
