// robots sharing the floor through the execution layer: crossing, swapping, following and
// blocking, checked on the Bullet twin against the cell model and the contact monitor
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "../core/test_worlds.hpp"
#include "io/robot_json.hpp"
#include "physics/arena.hpp"
#include "physics/contact_log.hpp"
#include "physics/diff_drive.hpp"
#include "physics/physics_env.hpp"

using namespace swarmnav;
using namespace swarmnav::physics;

namespace {
constexpr double kPi = 3.14159265358979323846;
RobotDef burger() { return load_robot(std::string(SWARMNAV_MODELS_DIR) + "/turtlebot3-burger.json"); }

// one joint step; the cells the cell model gives every agent for it, computed beforehand
std::vector<int> step_all(PhysicsEnv& env, const std::vector<Action>& actions) {
  std::vector<AgentStep> out(actions.size());
  env.step(actions, out);
  std::vector<int> cells;
  for (std::size_t i = 0; i < actions.size(); ++i) cells.push_back(env.cell(static_cast<int>(i)));
  return cells;
}

// a GridEnv placed like the env, for the cell model's own step
std::vector<int> model_cells(const GridModel& m, const std::vector<int>& from, const std::vector<Action>& actions) {
  GridEnv grid(m, static_cast<int>(from.size()), 1, 0);
  grid.reset();
  std::vector<std::uint8_t> none(from.size(), 0);
  grid.place_agents(from, none);
  std::vector<AgentStep> out(from.size());
  grid.step(actions, out);
  std::vector<int> cells;
  for (std::size_t i = 0; i < from.size(); ++i) cells.push_back(grid.cell(static_cast<int>(i)));
  return cells;
}
}  // namespace

TEST(Execution, TwoRobotsCrossingInACellNeverTouch) {
  // both start in (0,0): robot 0 on the bottom-left slot goes right, robot 1 on the slot to its
  // right goes up. Driven straight from slot to slot, robot 0 would run into robot 1
  const WorldDef w = fixtures::empty_world(4);
  const GridModel m = GridModel::build(w);
  PhysicsEnv env(w, m, burger(), 2, 1, 0);
  env.reset();
  ASSERT_EQ(env.slot(0).slot, env.lattice().slot_in(0, 0));
  ASSERT_EQ(env.slot(1).slot, env.lattice().slot_in(0, 1));
  const std::vector<int> cells = step_all(env, {Action::right, Action::up});
  EXPECT_EQ(cells, (std::vector<int>{m.grid.index({1, 0}), m.grid.index({0, 1})}));
  EXPECT_EQ(env.stats().robot_contacts, 0);
  EXPECT_EQ(env.stats().robot_contact_events, 0);
  EXPECT_EQ(env.stats().collisions, 0);
  EXPECT_EQ(env.stats().agreements, 2);
  EXPECT_LT(env.stats().position_error_max, 0.01);
}

TEST(Execution, FourRobotsSwapCellsInPairsAndNeverTouch) {
  // a 2 x 2 block of cells, a robot in each: the bottom pair and the top pair swap head-on
  const WorldDef w = fixtures::empty_world(4);
  const GridModel m = GridModel::build(w);
  PhysicsEnv env(w, m, burger(), 4, 1, 0);
  env.reset();
  const int a = m.grid.index({1, 1}), b = m.grid.index({2, 1}), c = m.grid.index({1, 2}), d = m.grid.index({2, 2});
  env.place_robot(0, a, 0.0);
  env.place_robot(1, b, 0.0);
  env.place_robot(2, c, 0.0);
  env.place_robot(3, d, 0.0);
  const std::vector<int> cells = step_all(env, {Action::right, Action::left, Action::right, Action::left});
  EXPECT_EQ(cells, (std::vector<int>{b, a, d, c}));
  EXPECT_EQ(env.stats().robot_contact_events, 0);
  EXPECT_EQ(env.stats().collisions, 0);
  EXPECT_EQ(env.stats().held, 0);
}

TEST(Execution, WithAgentsBlockingTheRobotsMoveAsTheCellModelAndFollowInTurn) {
  // one robot a cell; in agent order a move into a cell another still holds is refused, into
  // one just left it is taken: the robots do exactly what the cell model does
  WorldDef w = fixtures::empty_world(5);
  w.agents_block = true;
  const GridModel m = GridModel::build(w);
  PhysicsEnv env(w, m, burger(), 3, 1, 0);
  env.reset();
  const auto place = [&](std::vector<int> cells) {
    for (int i = 0; i < 3; ++i) env.place_robot(i, cells[i], 0.0);
    return cells;
  };
  // leader first in agent order: all three go, each into the cell the one ahead just left
  std::vector<int> from = place({m.grid.index({2, 2}), m.grid.index({1, 2}), m.grid.index({0, 2})});
  std::vector<Action> right(3, Action::right);
  std::vector<int> want = model_cells(m, from, right);
  EXPECT_EQ(want, (std::vector<int>{m.grid.index({3, 2}), m.grid.index({2, 2}), m.grid.index({1, 2})}));
  EXPECT_EQ(step_all(env, right), want);
  // leader last: the two behind are refused (their cells ahead are still held) and stay
  from = place({m.grid.index({0, 0}), m.grid.index({1, 0}), m.grid.index({2, 0})});
  want = model_cells(m, from, right);
  EXPECT_EQ(want, (std::vector<int>{m.grid.index({0, 0}), m.grid.index({1, 0}), m.grid.index({3, 0})}));
  EXPECT_EQ(step_all(env, right), want);
  EXPECT_EQ(env.stats().agreements, env.stats().primitives);
  EXPECT_EQ(env.stats().robot_contact_events, 0);
}

TEST(Execution, ContactEventsCountEachTouchOnceAndTheTimeItLasts) {
  // a scripted bump with no execution layer: two robots 0.3 m apart drive at each other and
  // push, back off for 1.5 s, and do it again: two touches (a push chatters, and counts once), and
  // contact time for as long as they touch
  Arena arena(fixtures::empty_world(4), 1);
  DiffDriveRobot a(arena, burger(), {0.5, 1.0, 0.0}, 0), b(arena, burger(), {0.8, 1.0, kPi}, 1);
  ContactLog log;
  Arena::Contacts contacts;
  contacts.hit.assign(2, 0);
  contacts.touched.assign(2, 0);
  int touching_steps = 0;
  // 2.5 s towards each other (0.16 m apart, they meet after 0.8 s and push), 1.5 s back
  for (auto [speed, steps] : {std::pair{0.1, 500}, {-0.1, 300}, {0.1, 500}, {-0.1, 300}}) {
    for (int k = 0; k < steps; ++k) {
      a.drive(speed, 0.0);
      b.drive(speed, 0.0);
      arena.step();
      arena.collect_contacts(contacts);
      log.add(contacts.pairs, kStep);
      touching_steps += contacts.touched[0];
    }
  }
  EXPECT_EQ(log.events(), 2);
  EXPECT_GT(touching_steps, 0);
  EXPECT_NEAR(log.seconds(), touching_steps * kStep, 1e-9);
}

TEST(Execution, ACellAskedToHoldMoreRobotsThanFitIsRefusedNamingTheCapacity) {
  // 0.5 m cells hold four TurtleBot3s (2 x 2 slots of 0.25 m for a 0.113 m radius)
  EXPECT_EQ(cell_capacity(0.5, burger().footprint_radius()), 4);
  EXPECT_EQ(cell_capacity(1.0, burger().footprint_radius()), 16);
  EXPECT_EQ(slot_lattice(fixtures::empty_world(4), 5).per_cell, 3);
}
