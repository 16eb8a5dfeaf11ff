// Nash-Q (Hu & Wellman 2003) for two agents, general-sum: one table per agent over the joint
// state and the joint action, both kept by the learner (each agent sees both rewards), and
//   Q_i(s, a) <- Q_i(s, a) + alpha [r_i + gamma NashQ_i(s') - Q_i(s, a)]
// where NashQ_i(s') is agent i's value of the equilibrium of the stage game (Q_0(s'), Q_1(s'))
// that select_equilibrium picks. Each agent plays its part of that equilibrium at s, with
// epsilon-exploration; an agent that has arrived plays no part (the game has one row or column)
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "core/grid_env.hpp"
#include "core/numerical_error.hpp"
#include "core/rng.hpp"
#include "core/step_env.hpp"
#include "learn/attempt_loop.hpp"
#include "learn/bimatrix_nash.hpp"
#include "learn/exploration.hpp"
#include "learn/foe_q.hpp"
#include "learn/friend_q.hpp"
#include "learn/params.hpp"
#include "learn/run_log.hpp"

namespace swarmnav {

// the equilibrium of every joint state's stage game, recomputed only after its Q rows changed;
// its strategies are over the four actions (an agent gone plays up with probability 1)
class NashStages {
 public:
  explicit NashStages(const std::vector<JointTable>& q) : q_(&q), solved_(q.front().q.size() / kJointActions) {}
  struct Game {
    bool fresh = false;
    BimatrixEquilibrium eq;
  };
  const BimatrixEquilibrium& at(int s, JointMask mask) {
    Game& g = solved_[static_cast<std::size_t>(s)][(mask.gone[0] ? 1 : 0) + (mask.gone[1] ? 2 : 0)];
    if (!g.fresh) {
      g.eq = solve(s, mask);
      g.fresh = true;
    }
    return g.eq;
  }
  void touch(int s) {
    for (Game& g : solved_[static_cast<std::size_t>(s)]) g.fresh = false;
  }

 private:
  // the stage game over the actions each agent still has (an agent gone: up alone)
  BimatrixEquilibrium solve(int s, JointMask mask) const {
    const int rows = mask.gone[0] ? 1 : kActionCount, columns = mask.gone[1] ? 1 : kActionCount;
    double a[kJointActions], b[kJointActions];
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < columns; ++c) {
        a[r * columns + c] = (*q_)[0].row(s)[r * kActionCount + c];
        b[r * columns + c] = (*q_)[1].row(s)[r * kActionCount + c];
      }
    return select_equilibrium(std::span<const double>(a, static_cast<std::size_t>(rows * columns)),
                              std::span<const double>(b, static_cast<std::size_t>(rows * columns)), rows, columns);
  }
  const std::vector<JointTable>* q_;
  std::vector<std::array<Game, 4>> solved_;  // by joint state and which agents are gone
};

template <StepEnv Env>
class NashQTrainer {
 public:
  NashQTrainer(const LearnParams& params, const GridModel& model, std::uint64_t seed, std::uint64_t run)
      : params_(params),
        observer_(params.observation, model),
        first_goal_(model.goal_cells.front()),
        tables_(make_tables()),
        stages_(tables_) {
    for (int i = 0; i < 2; ++i) rngs_.push_back(stream_rng(seed, run, stream::agent(i)));
  }

  int attempt(Env& env, int index, int max_steps, std::span<int> lengths, std::int64_t& agent_steps) {
    const Explorer x = Explorer::at_attempt(params_, index);
    env.reset();
    lengths[0] = lengths[1] = max_steps;
    JointObservation seen{&observer_};
    int s = seen.now(env);
    Action actions[2] = {Action::up, Action::up};
    AgentStep out[2];
    while (env.searching_count() > 0 && env.steps() < max_steps) {
      const bool searching[2] = {env.searching(0), env.searching(1)};
      const JointMask now{{!searching[0], !searching[1]}};
      const BimatrixEquilibrium& eq = stages_.at(s, now);
      for (int i = 0; i < 2; ++i) {
        if (!searching[i]) continue;
        const double* p = i == 0 ? eq.row.data() : eq.column.data();
        actions[i] = explore_or_sample(p, x.epsilon, rngs_[i]);
      }
      env.step(std::span<const Action>(actions, 2), std::span<AgentStep>(out, 2));
      const JointStepped step = joint_stepped(env, searching, actions, seen);
      // both tables learn from the same step, against the same equilibrium of s'
      double target[2] = {out[0].reward, out[1].reward};
      if (env.searching_count() > 0) {
        const BimatrixEquilibrium& future = stages_.at(step.next, step.after);
        target[0] += params_.gamma * future.row_value;
        target[1] += params_.gamma * future.column_value;
      }
      for (int i = 0; i < 2; ++i) {
        if (!searching[i]) continue;
        ++agent_steps;
        if (out[i].arrived) {
          lengths[i] = env.steps();
          target[i] = out[i].reward;  // no future for an agent on the goal
        }
        joint_update(tables_[i].row(s)[step.action], target[i], params_.alpha, "Nash-Q", i, index, env.steps());
      }
      stages_.touch(s);
      s = step.next;
    }
    return env.searching_count() == 0 ? env.steps() : max_steps;
  }

  // after(k) after attempt k (an evaluation curve's walks)
  template <class After = NoHook>
  void train(Env& env, int attempts, int max_steps, RunLog& log, const StopFlag* stop = nullptr, After after = {}) {
    run_attempts(*this, env, 2, attempts, max_steps, log, stop, after);
    log.q_abs_max = std::max(log.q_abs_max, joint_q_abs_max(tables_));
  }

  // the greedy joint policy for evaluation: each agent its equilibrium strategy's most likely
  // action (the memory starts afresh with each walk, at step 0)
  struct Policy {
    NashQTrainer* trainer;
    mutable JointObservation seen{&trainer->observer_};
    template <class E>
    void operator()(const E& env, std::span<Action> actions) const {
      if (env.steps() == 0) seen = JointObservation{&trainer->observer_};
      const JointMask mask{{!env.searching(0), !env.searching(1)}};
      const BimatrixEquilibrium& eq = trainer->stages_.at(seen.now(env), mask);
      Action played[2] = {Action::up, Action::up};
      for (int i = 0; i < 2; ++i)
        if (env.searching(i)) actions[i] = played[i] = most_likely(i == 0 ? eq.row.data() : eq.column.data());
      seen.took(played);
    }
  };
  Policy policy() { return {this}; }
  const std::vector<JointTable>& tables() const { return tables_; }
  // agent i's equilibrium value of the agents on cells s0 and s1 at an attempt's start
  double value(int agent, int s0, int s1) {
    const int cells[2] = {s0, s1}, none[2] = {kNoPreviousAction, kNoPreviousAction};
    const BimatrixEquilibrium& eq = stages_.at(observer_.joint_state(cells, first_goal_, none), {});
    return agent == 0 ? eq.row_value : eq.column_value;
  }

 private:
  std::vector<JointTable> make_tables() const {
    return {JointTable(observer_.joint_states(), params_.q_init), JointTable(observer_.joint_states(), params_.q_init)};
  }
  LearnParams params_;
  Observer observer_;
  int first_goal_;
  std::vector<JointTable> tables_;
  NashStages stages_;
  std::vector<Rng> rngs_;
};

}  // namespace swarmnav
