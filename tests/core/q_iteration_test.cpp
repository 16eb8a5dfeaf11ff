#include "core/q_iteration.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/optimum.hpp"
#include "test_worlds.hpp"

using namespace swarmnav;

namespace {
// the greedy walk on a Q table (ties to the lowest action) until the goal or a repeat
int greedy_length(const GridModel& m, const std::vector<double>& q, int goal) {
  int s = m.start;
  for (int steps = 1; steps <= m.state_count(); ++steps) {
    const double* row = &q[s * kActionCount];
    const int a = static_cast<int>(std::max_element(row, row + kActionCount) - row);
    const int t = m.next[s * kActionCount + a];
    if (t == kNoCell) return -1;  // a greedy bump into a wall never ends
    if (t == goal) return steps;
    s = t;
  }
  return -1;
}
}  // namespace

TEST(QIteration, OneStepFromTheGoalByHand) {
  // 2×2, goal (1,1): from (0,1) right enters the goal: Q = 100; up is a wall:
  // Q = -100 + gamma V(0,1) = -100 + 0.9 * 100 = -10
  const GridModel m = GridModel::build(default_world(2));
  const auto r = q_iteration(m, m.grid.index({1, 1}), 0.9);
  ASSERT_TRUE(r.converged);
  const int s = m.grid.index({0, 1});
  EXPECT_DOUBLE_EQ(r.q[s * kActionCount + static_cast<int>(Action::right)], 100.0);
  EXPECT_DOUBLE_EQ(r.q[s * kActionCount + static_cast<int>(Action::up)], -10.0);
  // from the start, two steps: -1 + 0.9 * 100 = 89
  EXPECT_DOUBLE_EQ(r.q[m.start * kActionCount + static_cast<int>(Action::up)], 89.0);
}

TEST(QIteration, GreedyPathLengthEqualsBfsOnTheThesisWorlds) {
  for (const char* name : {"case-1a", "case-1b", "case-1c", "case-2a", "case-2b"}) {
    const GridModel m = GridModel::build(fixtures::thesis_world(name));
    const auto optima = optimal_makespans(m, 1);
    const auto r = q_iteration(m, optima[0].goal, 0.9);
    ASSERT_TRUE(r.converged) << name;
    EXPECT_EQ(greedy_length(m, r.q, optima[0].goal), optima[0].length) << name;
  }
}

TEST(QIteration, ValueAtTheStartIsTheDiscountedReturnOfAShortestPath) {
  // V(start) = sum_{k<17} -gamma^k + gamma^17 * 100 along an 18-step path
  const GridModel m = GridModel::build(fixtures::thesis_world("case-1c"));
  const auto r = q_iteration(m, m.goal_cells[0], 0.9);
  double expected = 0.0;
  for (int k = 0; k < 17; ++k) expected -= std::pow(0.9, k);
  expected += std::pow(0.9, 17) * 100.0;
  const double* row = &r.q[m.start * kActionCount];
  EXPECT_NEAR(*std::max_element(row, row + kActionCount), expected, 1e-9);
}
