// Foe-Q (Littman's Friend-or-Foe Q with the other agent a foe; thesis §4.2.1, eq. 4.2) for two
// agents: agent 0 searches for the goal; agent 1 is an adversary paid -r_0, so it tries to
// block. One table Q(s, a0, a1) on the joint state; each stage game is solved exactly:
//   V(s) = max_pi min_a1 sum_a0 pi(a0) Q(s, a0, a1)
//   Q(s, a) <- Q(s, a) + alpha [r_0 + gamma V(s') - Q(s, a)]
// Agent 0 plays pi(s), the adversary its minimax strategy of the same game, both with
// epsilon-exploration. An attempt ends when agent 0 arrives (or at the cap).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "core/grid_env.hpp"
#include "core/numerical_error.hpp"
#include "core/rng.hpp"
#include "core/step_env.hpp"
#include "learn/attempt_loop.hpp"
#include "learn/evaluate.hpp"
#include "learn/exploration.hpp"
#include "learn/friend_q.hpp"
#include "learn/matrix_game.hpp"
#include "learn/params.hpp"
#include "learn/run_log.hpp"

namespace swarmnav {

// the solved stage game of every joint state, recomputed only after its Q row changed
class StageGames {
 public:
  explicit StageGames(const JointTable& q) : q_(&q), solved_(q.q.size() / kJointActions) {}
  struct Game {
    bool fresh = false;
    double value = 0.0;
    double pi[kActionCount] = {};     // agent 0
    double sigma[kActionCount] = {};  // the adversary
  };
  // the stage game of joint state s; with the adversary gone it is no game: V = max_a0 Q(s, a0, up)
  const Game& at(int s, bool adversary_gone = false);
  void touch(int s) { solved_[static_cast<std::size_t>(s)].fresh = false; }

 private:
  const JointTable* q_;
  std::vector<Game> solved_;
};

// a draw from a mixed strategy; ties of the greedy pick go to the lowest action
Action sample(const double* p, Rng& rng);
Action most_likely(const double* p);
// with probability epsilon a uniform action, else a draw from p (the joint learners' exploration)
inline Action explore_or_sample(const double* p, double epsilon, Rng& rng) {
  return rng.uniform01() < epsilon ? static_cast<Action>(rng.below(kActionCount)) : sample(p, rng);
}

template <StepEnv Env>
class FoeQTrainer {
 public:
  FoeQTrainer(const LearnParams& params, const GridModel& model, std::uint64_t seed, std::uint64_t run)
      : params_(params),
        observer_(params.observation, model),
        first_goal_(model.goal_cells.front()),
        table_(observer_.joint_states(), params.q_init),
        games_(table_) {
    for (int i = 0; i < 2; ++i) rngs_.push_back(stream_rng(seed, run, stream::agent(i)));
  }

  int attempt(Env& env, int index, int max_steps, std::span<int> lengths, std::int64_t& agent_steps) {
    const Explorer x = Explorer::at_attempt(params_, index);
    env.reset();
    lengths[0] = lengths[1] = max_steps;
    Action actions[2] = {Action::up, Action::up};
    AgentStep out[2];
    JointObservation seen{&observer_};
    while (env.searching(0) && env.steps() < max_steps) {
      const int s = seen.now(env);
      const bool adversary = env.searching(1);
      const auto& game = games_.at(s, !adversary);
      for (int i = 0; i < 2; ++i) {
        const double* p = i == 0 ? game.pi : game.sigma;
        actions[i] = explore_or_sample(p, x.epsilon, rngs_[i]);
      }
      if (!adversary) actions[1] = Action::up;  // an adversary on the goal has left the grid
      env.step(std::span<const Action>(actions, 2), std::span<AgentStep>(out, 2));
      seen.took(actions);
      agent_steps += adversary ? 2 : 1;
      if (adversary && out[1].arrived) lengths[1] = env.steps();
      double target = out[0].reward;
      if (out[0].arrived)
        lengths[0] = env.steps();
      else
        target += params_.gamma * games_.at(seen.now(env), !env.searching(1)).value;
      joint_update(table_.row(s)[static_cast<int>(actions[0]) * kActionCount + static_cast<int>(actions[1])], target,
                   params_.alpha, "Foe-Q", 0, index, env.steps());
      games_.touch(s);
    }
    return env.searching(0) ? max_steps : env.steps();
  }

  // after(k) after attempt k (an evaluation curve's walks)
  template <class After = NoHook>
  void train(Env& env, int attempts, int max_steps, RunLog& log, const StopFlag* stop = nullptr, After after = {}) {
    run_attempts(*this, env, 2, attempts, max_steps, log, stop, after);
    log.q_abs_max = std::max(log.q_abs_max, joint_q_abs_max(std::span<const JointTable>(&table_, 1)));
  }

  // evaluation: both play their most likely action; the walk ends when agent 0 arrives
  void evaluate(Env& env, int max_steps, RunLog& log) {
    log.greedy.clear();
    log.greedy_arrived.clear();
    const std::vector<int>& goals = env.model().goal_cells;
    for (std::size_t g = 0; g < goals.size(); ++g) {
      env.reset_frozen(goals[g]);
      // the walk to the first goal cell is kept for the snapshots, as greedy_walk keeps it
      if (g == 0) log.greedy_paths = {{env.cell(0)}, {env.cell(1)}};
      Action actions[2];
      AgentStep out[2];
      JointObservation seen{&observer_};
      while (env.searching(0) && env.steps() < max_steps) {
        const auto& game = games_.at(seen.now(env), !env.searching(1));
        actions[0] = most_likely(game.pi);
        const bool second = env.searching(1);
        actions[1] = second ? most_likely(game.sigma) : Action::up;
        env.step(std::span<const Action>(actions, 2), std::span<AgentStep>(out, 2));
        seen.took(actions);
        if (g == 0) {
          log.greedy_paths[0].push_back(out[0].cell);
          if (second) log.greedy_paths[1].push_back(out[1].cell);
        }
      }
      log.greedy.push_back(env.searching(0) ? max_steps : env.steps());
      log.greedy_arrived.push_back(!env.searching(0));
    }
  }

  // the minimax value of the agents on cells s0 and s1 at an attempt's start (no memory yet),
  // the goal on the model's first goal cell
  double value(int s0, int s1) {
    const int cells[2] = {s0, s1}, none[2] = {kNoPreviousAction, kNoPreviousAction};
    return games_.at(observer_.joint_state(cells, first_goal_, none)).value;
  }
  const JointTable& table() const { return table_; }

 private:
  LearnParams params_;
  Observer observer_;
  int first_goal_;
  JointTable table_;
  StageGames games_;
  std::vector<Rng> rngs_;
};

}  // namespace swarmnav
