// greedy evaluation (DESIGN §3 "Measures"): every agent follows its greedy policy (ties to
// the lowest action) from the start, moving obstacles frozen at their start cells
#pragma once

#include <span>
#include <vector>

#include "core/grid_env.hpp"
#include "learn/q_table.hpp"

namespace swarmnav {

// the makespan of the greedy joint policy towards `goal_cell`; `max_steps` if an agent never arrives
template <class Env>
int greedy_makespan(Env& env, std::span<const QTable> tables, int goal_cell, int max_steps) {
  const int n = env.agent_count();
  env.reset_frozen(goal_cell);
  // with shared cells the agents do not interact and each greedy walk is deterministic, so a
  // walk longer than the number of cells repeats a cell forever: stop there
  const bool independent = !env.model().agents_block;
  const int horizon = independent && env.state_count() < max_steps ? env.state_count() : max_steps;
  std::vector<Action> actions(n, Action::up);
  std::vector<AgentStep> out(n);
  while (env.searching_count() > 0 && env.steps() < horizon) {
    for (int i = 0; i < n; ++i)
      if (env.searching(i)) actions[i] = greedy_action(tables[i].row(env.cell(i)));
    env.step(actions, out);
  }
  return env.searching_count() == 0 ? env.steps() : max_steps;
}

// one greedy makespan per goal cell of the model (one cell when the goal is fixed)
template <class Env>
std::vector<int> greedy_makespans(Env& env, std::span<const QTable> tables, int max_steps) {
  std::vector<int> lengths;
  for (int goal : env.model().goal_cells) lengths.push_back(greedy_makespan(env, tables, goal, max_steps));
  return lengths;
}

}  // namespace swarmnav
