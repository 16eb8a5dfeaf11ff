#include "learn/exploration.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using namespace swarmnav;

namespace {
std::array<int, 4> histogram(const double* row, const Explorer& x, int draws, std::uint64_t seed) {
  Rng rng(seed);
  std::array<int, 4> h{};
  for (int i = 0; i < draws; ++i) ++h[static_cast<int>(select_action(row, x, rng))];
  return h;
}
}  // namespace

TEST(Exploration, EpsilonGreedyPicksTheBestWithOneMinusThreeQuartersEpsilon) {
  const double row[4] = {0.0, 5.0, 1.0, -2.0};
  const auto h = histogram(row, {Exploration::epsilon_greedy, 0.2, 1.0}, 100000, 3);
  // best: 1 - 0.2 + 0.2/4 = 0.85; each other: 0.05 (standard error about 0.0011 and 0.0007)
  EXPECT_NEAR(h[1] / 1e5, 0.85, 0.006);
  EXPECT_NEAR(h[0] / 1e5, 0.05, 0.004);
  EXPECT_NEAR(h[3] / 1e5, 0.05, 0.004);
}

TEST(Exploration, GreedyTiesAreBrokenAtRandomWhileLearning) {
  const double row[4] = {1.0, 3.0, 3.0, 0.0};
  const auto h = histogram(row, {Exploration::epsilon_greedy, 0.0, 1.0}, 20000, 5);
  EXPECT_EQ(h[0] + h[3], 0);
  EXPECT_NEAR(h[1] / 2e4, 0.5, 0.02);
}

TEST(Exploration, GreedyEvaluationTiesGoToTheLowestAction) {
  const double row[4] = {1.0, 3.0, 3.0, 0.0};
  EXPECT_EQ(greedy_action(row), Action::down);
}

TEST(Exploration, BoltzmannMatchesTheSoftmax) {
  const double row[4] = {0.0, 1.0, 2.0, 0.0};
  const auto h = histogram(row, {Exploration::boltzmann, 0.0, 1.0}, 200000, 11);
  const double z = 1.0 + std::exp(1.0) + std::exp(2.0) + 1.0;
  EXPECT_NEAR(h[2] / 2e5, std::exp(2.0) / z, 0.005);
  EXPECT_NEAR(h[1] / 2e5, std::exp(1.0) / z, 0.005);
  EXPECT_NEAR(h[0] / 2e5, 1.0 / z, 0.005);
}
