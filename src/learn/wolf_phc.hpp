// WoLF-PHC (Bowling & Veloso 2002): policy hill climbing with the win-or-learn-fast rates. Each
// agent, independently, keeps Q(s, a), a mixed policy pi(s) and its average policy pi_bar(s):
//   Q(s, a) <- Q(s, a) + alpha [r + gamma max_a' Q(s', a') - Q(s, a)]
//   C(s) <- C(s) + 1,   pi_bar(s) <- pi_bar(s) + (pi(s) - pi_bar(s)) / C(s)
//   delta = delta_win if sum_a pi(s, a) Q(s, a) > sum_a pi_bar(s, a) Q(s, a) (winning), else delta_lose
//   pi(s) moves by delta towards the greedy action, each other action giving up at most
//   delta / (|A| - 1)
// It acts by pi(s), with epsilon-exploration; the state is the agent's observation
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
#include "learn/foe_q.hpp"
#include "learn/observation.hpp"
#include "learn/params.hpp"
#include "learn/q_table.hpp"
#include "learn/run_log.hpp"

namespace swarmnav {

// one agent's policy hill climber over `states` states of `actions` actions each (the grid's
// four; a repeated matrix game's its own)
class PolicyHillClimber {
 public:
  PolicyHillClimber(int states, double q_init, int actions = kActionCount)
      : actions_(actions),
        q_(static_cast<std::size_t>(states) * actions, q_init),
        pi_(q_.size(), 1.0 / actions),
        average_(pi_),
        visits_(static_cast<std::size_t>(states), 0) {}

  // epsilon: a uniform action, else a draw from pi(s)
  int act(int s, double epsilon, Rng& rng) const {
    const auto n = static_cast<std::uint32_t>(actions_);
    if (rng.uniform01() < epsilon) return static_cast<int>(rng.below(n));
    const double* p = policy(s);
    const double u = rng.uniform01();
    double sum = 0.0;
    for (int k = 0; k < actions_ - 1; ++k)
      if (u < (sum += p[k])) return k;
    return actions_ - 1;
  }
  // one step's learning at s after action a: `target` is r + gamma max Q(s') (r at the goal)
  void learn(int s, int a, double target, double alpha, const WolfParams& rates) {
    double* q = row(q_, s);
    q[a] += alpha * (target - q[a]);
    double* pi = row(pi_, s);
    double* mean = row(average_, s);
    const double n = static_cast<double>(++visits_[static_cast<std::size_t>(s)]);
    double now = 0.0, then = 0.0;
    int best = 0;
    for (int k = 0; k < actions_; ++k) {
      mean[k] += (pi[k] - mean[k]) / n;
      now += pi[k] * q[k];
      then += mean[k] * q[k];
      if (q[k] > q[best]) best = k;  // ties to the lowest action
    }
    const double delta = now > then ? rates.delta_win : rates.delta_lose;
    double moved = 0.0;
    for (int k = 0; k < actions_; ++k) {
      if (k == best) continue;
      const double step = std::min(pi[k], delta / (actions_ - 1));
      pi[k] -= step;
      moved += step;
    }
    pi[best] += moved;
  }
  const double* q(int s) const { return &q_[static_cast<std::size_t>(s) * actions_]; }
  const double* policy(int s) const { return &pi_[static_cast<std::size_t>(s) * actions_]; }
  const double* average_policy(int s) const { return &average_[static_cast<std::size_t>(s) * actions_]; }
  double q_abs_max() const {
    double m = 0.0;
    for (double v : q_) m = std::max(m, std::abs(v));
    return m;
  }
  // pi as a table of the grid's four actions: its greedy action is the policy's most likely one
  // (ties to the lowest)
  QTable policy_table() const {
    QTable t(static_cast<int>(visits_.size()), 0.0, false);
    t.q.assign(pi_.begin(), pi_.end());
    return t;
  }

 private:
  double* row(std::vector<double>& v, int s) { return &v[static_cast<std::size_t>(s) * actions_]; }
  int actions_;
  std::vector<double> q_, pi_, average_;
  std::vector<std::uint32_t> visits_;
};

template <StepEnv Env>
class WolfPhcTrainer {
 public:
  WolfPhcTrainer(const LearnParams& params, int agents, const GridModel& model, std::uint64_t seed, std::uint64_t run)
      : params_(params), observer_(params.observation, model) {
    for (int i = 0; i < agents; ++i) {
      climbers_.emplace_back(observer_.states(), params.q_init);
      rngs_.push_back(stream_rng(seed, run, stream::agent(i)));
    }
    state_.resize(static_cast<std::size_t>(agents));
    action_.resize(static_cast<std::size_t>(agents));
    out_.resize(static_cast<std::size_t>(agents));
    was_.resize(static_cast<std::size_t>(agents));
  }

  int attempt(Env& env, int index, int max_steps, std::span<int> lengths, std::int64_t& agent_steps) {
    const int n = static_cast<int>(climbers_.size());
    const double epsilon = Explorer::at_attempt(params_, index).epsilon;
    env.reset();
    for (int i = 0; i < n; ++i) {
      state_[i] = observer_.state(env.cell(i), env.goal_of(i), kNoPreviousAction);
      lengths[i] = max_steps;
    }
    while (env.searching_count() > 0 && env.steps() < max_steps) {
      for (int i = 0; i < n; ++i) {
        was_[i] = env.searching(i);
        action_[i] = was_[i] ? static_cast<Action>(climbers_[i].act(state_[i], epsilon, rngs_[i])) : Action::up;
      }
      env.step(action_, out_);
      for (int i = 0; i < n; ++i) {
        if (!was_[i]) continue;
        ++agent_steps;
        const AgentStep& o = out_[i];
        const int next = observer_.state(o.cell, env.goal_of(i), remembered(action_[i]));
        double target = o.reward;
        if (o.arrived)
          lengths[i] = env.steps();
        else
          target += params_.gamma * max_value(climbers_[i].q(next));
        require_finite(target, [&] { return failure(i, index, env.steps(), target); });
        climbers_[i].learn(state_[i], static_cast<int>(action_[i]), target, params_.alpha, params_.wolf);
        state_[i] = next;
      }
    }
    return env.searching_count() == 0 ? env.steps() : max_steps;
  }

  // after(k) after attempt k (an evaluation curve's walks)
  template <class After = NoHook>
  void train(Env& env, int attempts, int max_steps, RunLog& log, const StopFlag* stop = nullptr, After after = {}) {
    run_attempts(*this, env, static_cast<int>(climbers_.size()), attempts, max_steps, log, stop, after);
    for (const PolicyHillClimber& c : climbers_) log.q_abs_max = std::max(log.q_abs_max, c.q_abs_max());
  }

  // each agent's pi as a table, for greedy_evaluation (its most likely action is the greedy one)
  std::vector<QTable> policy_tables() const {
    std::vector<QTable> tables;
    for (const PolicyHillClimber& c : climbers_) tables.push_back(c.policy_table());
    return tables;
  }
  const Observer& observer() const { return observer_; }
  const PolicyHillClimber& climber(int agent) const { return climbers_[static_cast<std::size_t>(agent)]; }

 private:
  std::string failure(int agent, int attempt, int step, double value) const {
    return "WoLF-PHC, agent " + std::to_string(agent) + ", attempt " + std::to_string(attempt) + ", step " +
           std::to_string(step) + ": a TD target became " + number_text(value);
  }
  LearnParams params_;
  Observer observer_;
  std::vector<PolicyHillClimber> climbers_;
  std::vector<Rng> rngs_;
  std::vector<int> state_;
  std::vector<Action> action_;
  std::vector<AgentStep> out_;
  std::vector<Flag> was_;
};

}  // namespace swarmnav
