// Friend-Q (Littman's Friend-or-Foe Q with every agent a friend; thesis §4.2.1) for two
// agents: each agent i learns Q_i on the joint state (s0, s1) and joint action (a0, a1),
//   Q_i(s, a) <- Q_i(s, a) + alpha [r_i + gamma max_a' Q_i(s', a') - Q_i(s, a)]   (eq. 4.1)
// and plays its own part of the joint action that maximises its table
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/grid_env.hpp"
#include "core/numerical_error.hpp"
#include "core/rng.hpp"
#include "core/step_env.hpp"
#include "learn/attempt_loop.hpp"
#include "learn/exploration.hpp"
#include "learn/observation.hpp"
#include "learn/params.hpp"
#include "learn/run_log.hpp"

namespace swarmnav {

inline constexpr int kJointActions = kActionCount * kActionCount;

// where a joint Q value went non-finite, for NumericalError
inline std::string joint_failure(const char* algo, int agent, int attempt, int step, double value) {
  return std::string(algo) + ", agent " + std::to_string(agent) + ", attempt " + std::to_string(attempt) + ", step " +
         std::to_string(step) + ": a joint Q value became " + number_text(value);
}

// one joint TD update, Q += alpha (target - Q), checked before it is stored
inline void joint_update(double& q, double target, double alpha, const char* algo, int agent, int attempt, int step) {
  const double updated = q + alpha * (target - q);
  require_finite(updated, [&] { return joint_failure(algo, agent, attempt, step, updated); });
  q = updated;
}

// one agent's table over joint states (Observer::joint_state) and joint actions:
// [s * 16 + a0 * 4 + a1]
struct JointTable {
  int states = 0;  // joint states
  std::vector<double> q;
  JointTable(std::int64_t joint_states, double init)
      : states(static_cast<int>(joint_states)), q(static_cast<std::size_t>(joint_states) * kJointActions, init) {}
  double* row(int s) { return &q[static_cast<std::size_t>(s) * kJointActions]; }
  const double* row(int s) const { return &q[static_cast<std::size_t>(s) * kJointActions]; }
};

// the joint state two agents observe, with their memories of the walk so far
struct JointObservation {
  const Observer* observer;
  int previous[2] = {kNoPreviousAction, kNoPreviousAction};
  template <class Env>
  int state(const Env& env, const int cell[2]) const {
    return observer->joint_state(cell, env.goal(), previous);
  }
  template <class Env>
  int now(const Env& env) const {
    const int cell[2] = {env.cell(0), env.cell(1)};
    return state(env, cell);
  }
  // what the agents took at a step (an arrived agent counts as playing up and remembers that)
  void took(const Action actions[2]) {
    for (int i = 0; i < 2; ++i) previous[i] = remembered(actions[i]);
  }
};

// which joint actions a state offers: an agent that has arrived counts as playing up, so the
// entries where it plays anything else never change and must not be chosen or maximised over
struct JointMask {
  bool gone[2] = {false, false};
  bool allows(int joint) const {
    return (!gone[0] || joint / kActionCount == 0) && (!gone[1] || joint % kActionCount == 0);
  }
};

// after a joint step from a state where `searching` searched: the joint action played (an agent
// that had arrived takes no part: its action is recorded as up), the next joint state (the
// memory told what was played), and who is gone now
struct JointStepped {
  int action;
  int next;
  JointMask after;
};
template <class Env>
JointStepped joint_stepped(const Env& env, const bool searching[2], const Action actions[2], JointObservation& seen) {
  const Action played[2] = {searching[0] ? actions[0] : Action::up, searching[1] ? actions[1] : Action::up};
  const int cells[2] = {env.cell(0), env.cell(1)};
  seen.took(played);
  return {static_cast<int>(played[0]) * kActionCount + static_cast<int>(played[1]), seen.state(env, cells),
          JointMask{{!env.searching(0), !env.searching(1)}}};
}

// the largest |Q| of joint tables, for the run's log
inline double joint_q_abs_max(std::span<const JointTable> tables) {
  double m = 0.0;
  for (const JointTable& t : tables)
    for (double v : t.q) m = std::max(m, std::abs(v));
  return m;
}

// the best allowed joint action of a row (ties: lowest index, or at random with `rng`)
int best_joint(const double* row, Rng* rng, JointMask mask = {});
double max_joint(const double* row, JointMask mask = {});

template <StepEnv Env>
class FriendQTrainer {
 public:
  FriendQTrainer(const LearnParams& params, const GridModel& model, std::uint64_t seed, std::uint64_t run)
      : params_(params), observer_(params.observation, model) {
    for (int i = 0; i < 2; ++i) {
      tables_.emplace_back(observer_.joint_states(), params.q_init);
      rngs_.push_back(stream_rng(seed, run, stream::agent(i)));
    }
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
      // each agent: its part of its table's best joint action, or a random one with prob. epsilon
      for (int i = 0; i < 2; ++i) {
        if (!searching[i]) continue;
        const int joint = best_joint(tables_[i].row(s), &rngs_[i], now);
        actions[i] = rngs_[i].uniform01() < x.epsilon
                         ? static_cast<Action>(rngs_[i].below(kActionCount))
                         : static_cast<Action>(i == 0 ? joint / kActionCount : joint % kActionCount);
      }
      env.step(std::span<const Action>(actions, 2), std::span<AgentStep>(out, 2));
      const JointStepped step = joint_stepped(env, searching, actions, seen);
      for (int i = 0; i < 2; ++i) {
        if (!searching[i]) continue;
        ++agent_steps;
        double target = out[i].reward;
        if (out[i].arrived)
          lengths[i] = env.steps();
        else
          target += params_.gamma * max_joint(tables_[i].row(step.next), step.after);
        joint_update(tables_[i].row(s)[step.action], target, params_.alpha, "Friend-Q", i, index, env.steps());
      }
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

  // the greedy joint policy for evaluation: ties to the lowest joint action (the memory starts
  // afresh with each walk, at step 0)
  struct Policy {
    const FriendQTrainer* trainer;
    mutable JointObservation seen{&trainer->observer_};
    template <class E>
    void operator()(const E& env, std::span<Action> actions) const {
      if (env.steps() == 0) seen = JointObservation{&trainer->observer_};
      const int s = seen.now(env);
      const JointMask mask{{!env.searching(0), !env.searching(1)}};
      Action played[2] = {Action::up, Action::up};
      for (int i = 0; i < 2; ++i) {
        if (!env.searching(i)) continue;
        const int joint = best_joint(trainer->tables_[i].row(s), nullptr, mask);
        actions[i] = played[i] = static_cast<Action>(i == 0 ? joint / kActionCount : joint % kActionCount);
      }
      seen.took(played);
    }
  };
  Policy policy() const { return {this}; }
  const std::vector<JointTable>& tables() const { return tables_; }

 private:
  LearnParams params_;
  Observer observer_;
  std::vector<JointTable> tables_;
  std::vector<Rng> rngs_;
};

}  // namespace swarmnav
