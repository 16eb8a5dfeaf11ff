#include "core/world_def.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace swarmnav;

namespace {
std::string field_of(const WorldDef& w) {
  const auto e = validate(w);
  return e ? e->field : "(valid)";
}
}  // namespace

TEST(WorldDef, DefaultWorldIsValid) { EXPECT_EQ(field_of(default_world(10)), "(valid)"); }

TEST(WorldDef, EachProblemNamesItsField) {
  WorldDef w = default_world(10);
  w.size = 1;
  EXPECT_EQ(field_of(w), "size");
  w = default_world(10);
  w.obstacles = {{1, 1}, {10, 2}};
  EXPECT_EQ(field_of(w), "obstacles[1]");
  w.obstacles = {{1, 1}, {1, 1}};
  EXPECT_EQ(field_of(w), "obstacles[1]");
  w.obstacles = {{0, 0}};
  EXPECT_EQ(field_of(w), "obstacles[0]");
  w.obstacles = {{9, 9}};
  EXPECT_EQ(field_of(w), "obstacles[0]");
  // the goal walled in
  w.obstacles = {{8, 9}, {9, 8}};
  EXPECT_EQ(field_of(w), "goal");
  w = default_world(10);
  w.moving_obstacles = {{{5, 5}, {{5, 5}, {5, 10}}}};
  EXPECT_EQ(field_of(w), "moving_obstacles[0].region[1]");
  w.moving_obstacles = {{{4, 4}, {{5, 5}}}};
  EXPECT_EQ(field_of(w), "moving_obstacles[0].start");
  w = default_world(10);
  w.cell_size = -0.5;
  EXPECT_EQ(field_of(w), "cell_size");
  w.cell_size = std::nan("");
  EXPECT_EQ(field_of(w), "cell_size");
}

TEST(WorldDef, MovingObstacleAtItsStartCanCutOffTheGoal) {
  WorldDef w = default_world(3);
  w.obstacles = {{2, 1}};
  w.moving_obstacles = {{{1, 2}, {{1, 2}, {1, 1}}}};
  EXPECT_EQ(field_of(w), "goal");
}
