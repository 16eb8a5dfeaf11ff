#include "learn/nash_q.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>

#include "core/grid_env.hpp"
#include "io/world_json.hpp"

using namespace swarmnav;

namespace {
// a 3 x 3 room where the agents block each other: a general-sum game (each agent is paid its own
// steps and arrival, and stands in the other's way)
WorldDef room() {
  return parse_world(R"({"name": "room", "size": 3, "agents_block": true, "start": [0, 0], "goal": [2, 2]})",
                     "room.json");
}

// Nash value iteration, independent of the learner: over every joint state (both cells, who
// has arrived), Q_i(s, a) = r_i + gamma V_i(s') from the cell model's own step, and V_i the
// selected equilibrium's value, swept until nothing moves
struct JointState {
  int cell[2];
  bool gone[2];
  auto operator<=>(const JointState&) const = default;
};
std::map<JointState, std::array<double, 2>> nash_value_iteration(const GridModel& m, double gamma) {
  GridEnv env(m, 2, 1, 0);
  std::map<JointState, std::array<double, 2>> v;
  std::vector<JointState> states;
  const int goal = m.goal_cells.front();
  for (int c0 = 0; c0 < m.state_count(); ++c0)
    for (int c1 = 0; c1 < m.state_count(); ++c1)
      for (int g = 0; g < 3; ++g) {  // both search, agent 0 gone, agent 1 gone
        const JointState s{{g == 1 ? goal : c0, g == 2 ? goal : c1}, {g == 1, g == 2}};
        if (m.fixed_blocked[static_cast<std::size_t>(s.cell[0])] ||
            m.fixed_blocked[static_cast<std::size_t>(s.cell[1])] || (!s.gone[0] && s.cell[0] == goal) ||
            (!s.gone[1] && s.cell[1] == goal) || (!s.gone[0] && !s.gone[1] && s.cell[0] == s.cell[1]) || v.contains(s))
          continue;
        v[s] = {0.0, 0.0};
        states.push_back(s);
      }
  for (int sweep = 0; sweep < 10000; ++sweep) {
    double moved = 0.0;
    for (const JointState& s : states) {
      const int rows = s.gone[0] ? 1 : kActionCount, columns = s.gone[1] ? 1 : kActionCount;
      std::vector<double> a(static_cast<std::size_t>(rows * columns)), b(a.size());
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c) {
          env.reset_frozen(goal);
          const std::uint8_t gone[2] = {s.gone[0], s.gone[1]};
          env.place_agents(s.cell, gone);
          const Action act[2] = {static_cast<Action>(r), static_cast<Action>(c)};
          AgentStep out[2];
          env.step(act, out);
          const JointState next{{env.cell(0), env.cell(1)}, {!env.searching(0), !env.searching(1)}};
          double q[2];
          for (int i = 0; i < 2; ++i) {
            if (s.gone[i]) {
              q[i] = 0.0;
              continue;
            }
            q[i] = out[i].reward;
            if (!out[i].arrived && (!next.gone[0] || !next.gone[1])) q[i] += gamma * v.at(next)[i];
          }
          a[static_cast<std::size_t>(r * columns + c)] = q[0];
          b[static_cast<std::size_t>(r * columns + c)] = q[1];
        }
      const BimatrixEquilibrium e = select_equilibrium(a, b, rows, columns);
      std::array<double, 2>& value = v[s];
      moved = std::max({moved, std::abs(value[0] - e.row_value), std::abs(value[1] - e.column_value)});
      value = {e.row_value, e.column_value};
    }
    if (moved < 1e-12) break;
  }
  return v;
}
}  // namespace

TEST(NashQ, ItsValuesAreNashValueIterationsOnAGeneralSumGridGame) {
  const GridModel m = GridModel::build(room());
  LearnParams p;
  p.epsilon = {ScheduleKind::constant, 1.0, 1.0, 1.0, 1};  // every joint action, uniformly
  NashQTrainer<GridEnv> t(p, m, 5, 0);
  GridEnv env(m, 2, 5, 0);
  RunLog log;
  t.train(env, 20000, 200, log);
  env.reset();
  const int s0 = env.cell(0), s1 = env.cell(1);
  const auto truth = nash_value_iteration(m, p.gamma);
  const std::array<double, 2> want = truth.at({{s0, s1}, {false, false}});
  EXPECT_NEAR(t.value(0, s0, s1), want[0], 1e-3);
  EXPECT_NEAR(t.value(1, s0, s1), want[1], 1e-3);
  // both reach the goal in a few steps: each value between a handful of steps' cost and the goal's 100
  for (double w : want) {
    EXPECT_GT(w, 80.0);
    EXPECT_LT(w, 100.0);
  }
}
