#include "learn/evaluate.hpp"

#include <gtest/gtest.h>

#include "../core/test_worlds.hpp"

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
