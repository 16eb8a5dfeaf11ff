#include "learn/cohesion.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace swarmnav;

namespace {

// the three calls CohesionMeter makes of an env
struct Agents {
  std::vector<int> cells;
  std::vector<bool> searching_now;
  int agent_count() const { return static_cast<int>(cells.size()); }
  int cell(int i) const { return cells[i]; }
  bool searching(int i) const { return searching_now[i]; }
};

}  // namespace

TEST(CohesionMeter, MeansThePairwiseManhattanDistancesOfTheAgentsStillSearching) {
  const Grid grid{10};
  CohesionMeter meter(grid);
  // (0,0), (2,0), (0,3) searching, (9,9) arrived: pairs 2, 3 and 2 + 3, mean 10/3
  meter.add(Agents{{0, 2, 30, 99}, {true, true, true, false}});
  // one agent searching: no pair, the step does not count
  meter.add(Agents{{0, 2, 30, 99}, {false, true, false, false}});
  // (1,1) and (4,5): 3 + 4
  meter.add(Agents{{11, 99, 54, 0}, {true, false, true, false}});
  EXPECT_EQ(meter.steps(), 2);
  EXPECT_DOUBLE_EQ(meter.sum(), 10.0 / 3.0 + 7.0);
}

TEST(CohesionMeter, AgentsOnOneCellHaveCohesionZero) {
  CohesionMeter meter(Grid{5});
  meter.add(Agents{{12, 12, 12}, {true, true, true}});
  EXPECT_EQ(meter.steps(), 1);
  EXPECT_EQ(meter.sum(), 0.0);
}
