#include "learn/wolf_phc.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../core/test_worlds.hpp"
#include "core/grid_env.hpp"

using namespace swarmnav;

namespace {
// repeated matching pennies between two policy hill climbers of two actions and one state
// (gamma 0: the target is the reward), 10^6 rounds; the largest distance of either policy from
// (0.5, 0.5) over the last tenth of them
double late_distance_from_half(const WolfParams& rates) {
  PolicyHillClimber row(1, 0.0, 2), column(1, 0.0, 2);
  Rng r0 = stream_rng(1, 0, 0), r1 = stream_rng(1, 0, 1);
  constexpr long kRounds = 1'000'000;
  double worst = 0.0;
  for (long t = 0; t < kRounds; ++t) {
    const int a0 = row.act(0, 0.05, r0), a1 = column.act(0, 0.05, r1);
    const double r = a0 == a1 ? 1.0 : -1.0;  // the row player matches, the column player mismatches
    row.learn(0, a0, r, 0.1, rates);
    column.learn(0, a1, -r, 0.1, rates);
    if (t >= kRounds * 9 / 10)
      worst = std::max({worst, std::abs(row.policy(0)[0] - 0.5), std::abs(column.policy(0)[0] - 0.5)});
  }
  return worst;
}
}  // namespace

TEST(WolfPhc, ConvergesInMatchingPenniesWherePlainPhcCycles) {
  // Bowling & Veloso's experiment: learning fast while losing (delta_lose = 4 delta_win) spirals
  // in to the mixed equilibrium; one rate for both keeps orbiting it
  EXPECT_LT(late_distance_from_half({0.0001, 0.0004}), 0.05);
  EXPECT_GT(late_distance_from_half({0.0004, 0.0004}), 0.3);
}

TEST(WolfPhc, ThePolicyStepMovesDeltaTowardsTheGreedyActionAndAveragesTheVisits) {
  // by hand: Q = (0, 0, 0, 0) + 0.5 (10 - 0) on action 2 -> greedy 2; pi uniform (0.25 each)
  // equals its average, so not winning: delta_lose 0.3, each other action gives 0.1
  PolicyHillClimber c(1, 0.0);
  c.learn(0, 2, 10.0, 0.5, {0.03, 0.3});
  EXPECT_DOUBLE_EQ(c.q(0)[2], 5.0);
  EXPECT_DOUBLE_EQ(c.policy(0)[2], 0.25 + 0.3);
  for (int a : {0, 1, 3}) EXPECT_DOUBLE_EQ(c.policy(0)[a], 0.15);
  EXPECT_DOUBLE_EQ(c.average_policy(0)[2], 0.25);  // the average of the one visit, before the step
  // now winning (Q(2) = 7.5; pi earns 0.55 x 7.5 > the new average 0.4 x 7.5): delta_win 0.03, 0.01 from each other
  c.learn(0, 2, 10.0, 0.5, {0.03, 0.3});
  EXPECT_NEAR(c.policy(0)[2], 0.55 + 0.03, 1e-15);
  EXPECT_NEAR(c.average_policy(0)[2], 0.25 + (0.55 - 0.25) / 2.0, 1e-15);
  // an action at zero gives nothing: the step takes min(pi, delta / 3)
  PolicyHillClimber d(1, 0.0);
  for (int k = 0; k < 100; ++k) d.learn(0, 1, 1.0, 0.5, {0.3, 0.9});
  EXPECT_NEAR(d.policy(0)[1], 1.0, 1e-12);
  EXPECT_GE(d.policy(0)[0], 0.0);
}

TEST(WolfPhc, AloneItLearnsTheShortestPath) {
  // one agent on case I(a): its policy's greedy walk is the BFS optimum (18 steps)
  const GridModel m = GridModel::build(fixtures::thesis_world("case-1a"));
  LearnParams p;
  WolfPhcTrainer<GridEnv> t(p, 1, m, 3, 0);
  GridEnv env(m, 1, 3, 0);
  RunLog log;
  t.train(env, 2500, 5000, log);
  GridEnv walk(m, 1, 3, 0, GridEnv::Streams::evaluation);
  RunLog walked;
  greedy_evaluation(walk, t.policy_tables(), 5000, walked, t.observer());
  ASSERT_EQ(walked.greedy.size(), 1u);
  EXPECT_EQ(walked.greedy[0], 18);
}
