// GridEnv: the changing data of the exact cell model (docs/semantics.md §9).
// One step: every searching agent moves at once against the current obstacles and is
// rewarded; then each moving obstacle moves; then a goal that moves every step moves.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/branch_free.hpp"
#include "core/grid_model.hpp"
#include "core/rng.hpp"

namespace swarmnav {

// what one agent sees after a step
struct AgentStep {
  int cell = 0;  // its state: the cell it is in
  double reward = 0.0;
  bool arrived = false;   // it entered the goal on this step
  bool collided = false;  // it hit a wall or an obstacle (and paid the collision reward, whatever its value)
};

class GridEnv {
 public:
  // a step is a function of the cells and the actions (and the obstacles' streams): a greedy
  // walk with the obstacles frozen that comes back to a state repeats itself
  static constexpr bool deterministic_steps = true;

  // which streams move the obstacles: the training's, or a greedy evaluation's own
  enum class Streams { training, evaluation };

  // the env of run `run` of an experiment seeded with `seed`; the model must outlive it
  GridEnv(const GridModel& model, int agents, std::uint64_t seed, std::uint64_t run,
          Streams streams = Streams::training);

  // a new attempt: agents and obstacles on their start cells, a moving goal drawn anew
  void reset();
  // a greedy evaluation: obstacles frozen at their start cells, the goal pinned to `goal_cell`
  // (with the agents' own goals, each seeks its own and `goal_cell` is ignored)
  void reset_frozen(int goal_cell);
  // a greedy evaluation with the obstacles moving from their start cells under this env's
  // streams, the goal pinned to `goal_cell` (a goal moving every step stays put too)
  void reset_moving(int goal_cell);

  // actions[i] of every agent still searching; out[i] is written for those agents only
  void step(std::span<const Action> actions, std::span<AgentStep> out);

  // for a physical twin that moves the agents itself: take their cells as measured, mark who
  // has arrived, then let the obstacles (and a per-step goal) move as after a grid step
  void place_agents(std::span<const int> cells, std::span<const std::uint8_t> arrived);
  void advance_world();

  // the cell the cell model gives an agent for an action, ignoring the other agents (exact
  // with shared cells): what a physical twin's transition is compared with
  int predict(int agent, Action a) const {
    const int to = target(cells_[agent], a);
    return to == kNoCell ? cells_[agent] : to;
  }

  // the cells the cell model gives every agent for a joint action, the others' moves included
  // (with agents_block, in agent order as step() resolves them), without taking the step
  void predict_joint(std::span<const Action> actions, std::span<int> cells) const;

  int agent_count() const { return static_cast<int>(cells_.size()); }
  int state_count() const { return model_->state_count(); }
  int cell(int agent) const { return cells_[agent]; }
  bool searching(int agent) const { return searching_[agent] != 0; }
  int searching_count() const { return searching_count_; }
  int goal() const { return goal_; }
  int goal_of(int agent) const { return goal_of_[agent]; }
  int steps() const { return steps_; }
  const std::vector<int>& obstacle_cells() const { return movers_; }
  const GridModel& model() const { return *model_; }

 private:
  // the cell an action leads to, or kNoCell for a wall, a fixed or a moving obstacle
  int target(int from, Action a) const {
    const int to = model_->next[from * kActionCount + static_cast<int>(a)];
    return to == kNoCell || (occupancy_[to] & kObstacle) ? kNoCell : to;
  }
  void start_attempt();
  void move_agents_shared(std::span<const Action> actions, std::span<AgentStep> out);
  void move_agents_blocking(std::span<const Action> actions, std::span<AgentStep> out);
  void move_obstacles();
  void move_goal();
  void arrive(int agent, AgentStep& out);
  void set_goal(int cell);  // the shared goal, for every agent

  const GridModel* model_;
  std::vector<int> start_cells_;
  std::vector<int> cells_;
  std::vector<Flag> searching_;
  // per cell (and one sentinel cell past the grid, always an obstacle), what a move into it
  // meets, in one word: a moving obstacle's options are then one load each
  static constexpr std::uint32_t kAgentCount =
      0xffff;  // the low bits: how many searching agents are there (at most 64)
  static constexpr std::uint32_t kObstacle = 1u << 16;  // a moving obstacle
  static constexpr std::uint32_t kGoal = 1u << 17;      // the goal (or any agent's own goal)
  std::vector<std::uint32_t> occupancy_;
  std::vector<int> movers_;
  std::vector<Rng> mover_rng_;
  Rng goal_rng_;
  int goal_ = 0;
  std::vector<int> goal_of_;  // each agent's goal: the shared one, or its own
  int steps_ = 0;
  int searching_count_ = 0;
  bool frozen_ = false;
  bool goal_pinned_ = false;
};

inline void GridEnv::arrive(int agent, AgentStep& out) {
  out.reward = model_->rewards.goal;
  out.arrived = true;
  searching_[agent] = 0;
  --searching_count_;
  --occupancy_[cells_[agent]];  // an agent that arrives leaves the grid
}

inline void GridEnv::advance_world() {
  if (frozen_) return;
  if (!movers_.empty()) move_obstacles();
  if (model_->goal_motion == GoalMotion::per_step && !goal_pinned_) move_goal();
}

// shared cells: every agent moves against the obstacles as they were at the step's start
inline void GridEnv::move_agents_shared(std::span<const Action> actions, std::span<AgentStep> out) {
  const GridModel& m = *model_;
  for (int i = 0; i < agent_count(); ++i) {
    if (!searching_[i]) continue;
    AgentStep& o = out[i];
    o.arrived = false;
    const int from = cells_[i];
    const int to = target(from, actions[i]);
    // a refused move stays where it was and costs a collision: its cell and reward are picked
    // without a further branch (the wall-or-obstacle test in target() stays a branch: bench/RESULTS.md "What
    // mattered")
    const bool refused = to == kNoCell;
    const int now = select_without_branch(refused, from, to);
    const double reward[2] = {m.rewards.step, m.rewards.collision};
    --occupancy_[from];
    ++occupancy_[now];
    cells_[i] = o.cell = now;
    o.reward = reward[refused];
    o.collided = refused;
    if (to == goal_of_[i]) arrive(i, o);
  }
}

// the agents move (docs/semantics.md §9), then the obstacles and the goal
inline void GridEnv::step(std::span<const Action> actions, std::span<AgentStep> out) {
  ++steps_;
  if (model_->agents_block)
    move_agents_blocking(actions, out);
  else
    move_agents_shared(actions, out);
  advance_world();
}

}  // namespace swarmnav
