#include "learn/evaluate.hpp"

#include <gtest/gtest.h>

#include "../core/test_worlds.hpp"
#include "core/optimum.hpp"
#include "core/shortest_path.hpp"

using namespace swarmnav;

TEST(Evaluate, FinalLoopIsOnePeriodFromTheLoopsFirstCell) {
  // 0 -> 1 -> 2 -> 3 -> 2 -> 3 -> 2: the loop is {2, 3}
  EXPECT_EQ(final_loop({0, 1, 2, 3, 2, 3, 2}), (std::vector<int>{2, 3}));
  EXPECT_EQ(final_loop({0, 1, 2, 3, 2, 3, 2, 3}), (std::vector<int>{3, 2}));
  // a move into a wall, again and again
  EXPECT_EQ(final_loop({4, 5, 5, 5}), (std::vector<int>{5}));
}

TEST(Evaluate, AGreedyWalkCyclingBetweenTwoBandCellsIsALoopInTheBand) {
  // case III(a): up the left column to (0, 8), then right and left between (0, 8) and (1, 8)
  const GridModel m = GridModel::build(fixtures::thesis_world("case-3a"));
  std::vector<QTable> tables{QTable(m.state_count(), 0.0, false)};
  for (int y = 0; y < 8; ++y) tables[0].at(m.grid.index({0, y}), Action::up) = 1.0;
  tables[0].at(m.grid.index({0, 8}), Action::right) = 1.0;
  tables[0].at(m.grid.index({1, 8}), Action::left) = 1.0;
  GridEnv env(m, 1, 1, 0);
  RunLog log;
  greedy_evaluation(env, tables, 5000, log);
  ASSERT_EQ(log.greedy_loops.size(), 20u);
  int arrived = 0;
  for (std::size_t g = 0; g < 20; ++g) {
    const Cell goal = m.grid.cell(m.goal_cells[g]);
    const bool on_the_way = goal == Cell{0, 8} || goal == Cell{1, 8};
    EXPECT_EQ(static_cast<bool>(log.greedy_arrived[g]), on_the_way);
    arrived += on_the_way;
    if (on_the_way) {
      EXPECT_EQ(log.greedy_loops[g].length, 0);
    } else {
      EXPECT_EQ(log.greedy_loops[g].length, 2);
      EXPECT_TRUE(log.greedy_loops[g].in_band);
    }
  }
  EXPECT_EQ(arrived, 2);
}

namespace {
// a greedy table that walks a shortest path to `goal` with the moving obstacles' cells free
std::vector<QTable> homing_table(const GridModel& m, int goal) {
  const ShortestPathTree tree = shortest_path_tree(m.grid, m.fixed_blocked, m.grid.cell(goal));
  std::vector<QTable> tables{QTable(m.state_count(), 0.0, false)};
  for (int c = 0; c < m.state_count(); ++c) {
    Action best = Action::up;
    int closest = -1;  // none yet
    for (Action a : kActions) {
      const int to = m.next[c * kActionCount + static_cast<int>(a)];
      if (to == kNoCell || tree.dist[to] == kUnreachable) continue;
      if (closest < 0 || tree.dist[to] < closest) closest = tree.dist[to], best = a;
    }
    tables[0].at(c, best) = 1.0;
  }
  return tables;
}
}  // namespace

TEST(Evaluate, WithObstaclesMovingEachGoalCellGetsItsRolloutsNoneShorterThanTheFreeOptimum) {
  // case II(a): a fixed goal, moving obstacles; the walk is the shortest with their cells free
  const GridModel m = GridModel::build(fixtures::thesis_world("case-2a"));
  const std::vector<QTable> tables = homing_table(m, m.goal_cells[0]);
  const int free_optimum = optimal_makespans(m, 1, true)[0].length;
  GridEnv env(m, 1, 1, 0, GridEnv::Streams::evaluation);
  RunLog log;
  greedy_evaluation(env, tables, 5000, log, {}, EvaluationPlan{true, 10});
  EXPECT_EQ(log.rollouts, 10);
  ASSERT_EQ(log.greedy.size(), 10u);
  EXPECT_TRUE(log.greedy_loops.empty());  // a walk among moving obstacles is no loop on its cells
  int arrived = 0;
  for (std::size_t r = 0; r < 10; ++r)
    if (log.greedy_arrived[r]) {
      EXPECT_GE(log.greedy[r], free_optimum) << r;
      ++arrived;
    }
  EXPECT_GT(arrived, 0);
  // frozen: one walk, the obstacles at their start cells
  greedy_evaluation(env, tables, 5000, log, {}, EvaluationPlan{false, 10});
  EXPECT_EQ(log.rollouts, 1);
  EXPECT_EQ(log.greedy.size(), 1u);
  // a world without moving obstacles walks once whatever the plan
  const GridModel still = GridModel::build(fixtures::thesis_world("case-1a"));
  GridEnv still_env(still, 1, 1, 0);
  greedy_evaluation(still_env, homing_table(still, still.goal_cells[0]), 5000, log, {}, EvaluationPlan{true, 10});
  EXPECT_EQ(log.greedy, std::vector<int>{18});
}

TEST(Evaluate, AWalkOnItsOwnStatesStopsWhereItFirstComesBack) {
  // case I(a): up from (0, 0), down from (0, 1): back at the start after two steps, for ever
  const GridModel m = GridModel::build(fixtures::thesis_world("case-1a"));
  std::vector<QTable> tables{QTable(m.state_count(), 0.0, false)};
  tables[0].at(m.grid.index({0, 1}), Action::down) = 1.0;
  GridEnv env(m, 1, 1, 0);
  std::vector<std::vector<int>> paths;
  const GreedyWalk w = greedy_walk(env, TablePolicy{tables}, m.goal_cells[0], 5000, &paths);
  EXPECT_FALSE(w.arrived);
  EXPECT_EQ(w.length, 5000);  // counted at the cap, as a walk to the horizon is
  EXPECT_EQ(env.steps(), 2);
  EXPECT_EQ(paths[0], (std::vector<int>{m.grid.index({0, 0}), m.grid.index({0, 1}), m.grid.index({0, 0})}));
  EXPECT_EQ(final_loop(paths[0]), (std::vector<int>{m.grid.index({0, 0}), m.grid.index({0, 1})}));
}
