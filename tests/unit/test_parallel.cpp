// How many frequencies a sweep solves at once (pipeline.hpp,
// docs/performance.md "Frequencies in parallel").
#include <gtest/gtest.h>

#include "run/pipeline.hpp"

using hydra::concurrent_frequencies;
using hydra::ConcurrentFrequencies;

namespace {
constexpr double MB = 1e6;
constexpr auto automatic = ConcurrentFrequencies::automatic;
constexpr auto yes = ConcurrentFrequencies::yes;
constexpr auto no = ConcurrentFrequencies::no;
}  // namespace

TEST(ParallelFrequencies, AutomaticBelowTheCrossoverOnly) {
  const int small = 256, crossover = hydra::kConcurrentMaxUnknowns;
  EXPECT_EQ(concurrent_frequencies(automatic, 2, 40, small, 10 * MB, 1e4 * MB), 2);
  EXPECT_EQ(concurrent_frequencies(automatic, 2, 40, crossover, 10 * MB, 1e4 * MB), 2);
  EXPECT_EQ(concurrent_frequencies(automatic, 2, 40, crossover + 1, 10 * MB, 1e4 * MB), 1);
  EXPECT_EQ(concurrent_frequencies(yes, 2, 40, crossover + 1, 10 * MB, 1e4 * MB), 2);  // forced
  EXPECT_EQ(concurrent_frequencies(no, 2, 40, small, 10 * MB, 1e4 * MB), 1);
}

TEST(ParallelFrequencies, NeverMoreThanThreadsOrFrequencies) {
  EXPECT_EQ(concurrent_frequencies(automatic, 8, 40, 256, 10 * MB, 1e4 * MB), 8);
  EXPECT_EQ(concurrent_frequencies(automatic, 8, 3, 256, 10 * MB, 1e4 * MB), 3);
  EXPECT_EQ(concurrent_frequencies(yes, 8, 1, 256, 10 * MB, 1e4 * MB), 1);
  EXPECT_EQ(concurrent_frequencies(yes, 1, 40, 256, 10 * MB, 1e4 * MB), 1);
}

// k frequencies hold k times the matrices: at most the safe fraction of the
// available memory, forced or not.
TEST(ParallelFrequencies, MemoryCapsTheWorkers) {
  const double available = 1000 * MB, fraction = hydra::kConcurrentMemoryFraction;
  const double each = fraction * available / 3.5;  // room for 3
  EXPECT_EQ(concurrent_frequencies(automatic, 8, 40, 256, each, available), 3);
  EXPECT_EQ(concurrent_frequencies(yes, 8, 40, 256, each, available), 3);
  EXPECT_EQ(concurrent_frequencies(yes, 8, 40, 256, fraction * available / 1.5, available), 1);
  EXPECT_EQ(concurrent_frequencies(yes, 8, 40, 256, 2 * available, available), 1);
  EXPECT_EQ(concurrent_frequencies(automatic, 8, 40, 256, each, 0.0), 1);  // nothing known to be available
}
