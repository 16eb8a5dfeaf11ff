#include "core/rng.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace swarmnav;

TEST(Rng, SplitmixMatchesTheReferenceSequence) {
  // the reference splitmix64 seeded with 0 (Vigna's splitmix64.c): the first output
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafULL);
}

TEST(Rng, SameSeedSameStreamDifferentSeedOther) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_NE(x, c.next());
  }
}

TEST(Rng, StreamsOfOneRunDiffer) {
  Rng agent0 = stream_rng(1, 0, stream::agent(0));
  Rng agent1 = stream_rng(1, 0, stream::agent(1));
  Rng run1 = stream_rng(1, 1, stream::agent(0));
  const auto x = agent0.next();
  EXPECT_NE(x, agent1.next());
  EXPECT_NE(x, run1.next());
}

TEST(Rng, BelowIsUniform) {
  // chi-square over 7 bins of 70000 draws: 6 degrees of freedom, 22.5 is the 0.1 % tail
  Rng rng(7);
  std::array<int, 7> bins{};
  for (int i = 0; i < 70000; ++i) ++bins[rng.below(7)];
  double chi2 = 0.0;
  for (int count : bins) chi2 += (count - 10000.0) * (count - 10000.0) / 10000.0;
  EXPECT_LT(chi2, 22.5);
}

TEST(Rng, Uniform01InRangeWithTheRightMean) {
  Rng rng(9);
  double sum = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  // the standard error of the mean of 1e5 uniforms is 0.0009
  EXPECT_NEAR(sum / 100000.0, 0.5, 0.005);
}
