// Trainer<Env>: independent tabular learners, one Q table and one random stream per agent,
// driven through any env with GridEnv's step contract:
//   reset(); step(actions, out); agent_count(); state_count(); cell(i); searching(i);
//   searching_count(); steps()
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/grid_env.hpp"
#include "core/rng.hpp"
#include "learn/algorithm.hpp"
#include "learn/exploration.hpp"
#include "learn/params.hpp"
#include "learn/q_table.hpp"
#include "learn/run_log.hpp"

namespace swarmnav {

template <class Env>
class Trainer {
 public:
  Trainer(const AlgorithmDef& algo, const LearnParams& params, int agents, int states, std::uint64_t seed,
          std::uint64_t run)
      : algo_(algo), params_(params) {
    const bool count_visits = params.alpha_schedule == AlphaSchedule::visits;
    for (int i = 0; i < agents; ++i) {
      tables_.emplace_back(states, params.q_init, count_visits);
      rngs_.push_back(stream_rng(seed, run, stream::agent(i)));
    }
    state_.resize(agents);
    action_.resize(agents);
    out_.resize(agents);
    was_searching_.resize(agents);
  }

  // one attempt from reset to the last arrival or the cap; lengths[i] gets agent i's steps
  int attempt(Env& env, int index, int max_steps, std::span<int> lengths, std::int64_t& agent_steps) {
    return algo_.target == TdTarget::sarsa ? run_attempt<TdTarget::sarsa>(env, index, max_steps, lengths, agent_steps)
                                           : run_attempt<TdTarget::q_max>(env, index, max_steps, lengths, agent_steps);
  }

  // a whole run: `attempts` attempts with learning carried over
  void train(Env& env, int attempts, int max_steps, RunLog& log) {
    const int n = static_cast<int>(tables_.size());
    log.agents = n;
    log.makespan.resize(attempts);
    log.agent_length.resize(static_cast<std::size_t>(attempts) * n);
    for (int k = 0; k < attempts; ++k)
      log.makespan[k] = attempt(env, k, max_steps, std::span<int>(&log.agent_length[static_cast<std::size_t>(k) * n], n),
                                log.agent_steps);
    log.cohesion_sum = cohesion_sum_;
    log.cohesion_steps = cohesion_steps_;
  }

  std::span<const QTable> tables() const { return tables_; }
  std::span<QTable> tables() { return tables_; }

 private:
  double rate(QTable& t, int k) {
    if (params_.alpha_schedule == AlphaSchedule::constant) return params_.alpha;
    return 1.0 / (1.0 + static_cast<double>(t.visits[k]++));
  }

  // cohesion (DESIGN §3): the mean pairwise Manhattan distance of the agents still searching
  void add_cohesion(const Env& env) {
    const Grid grid = env.model().grid;
    int pairs = 0;
    long long distance = 0;
    for (int i = 0; i < env.agent_count(); ++i) {
      if (!env.searching(i)) continue;
      for (int j = i + 1; j < env.agent_count(); ++j) {
        if (!env.searching(j)) continue;
        distance += manhattan(grid.cell(env.cell(i)), grid.cell(env.cell(j)));
        ++pairs;
      }
    }
    if (pairs == 0) return;
    cohesion_sum_ += static_cast<double>(distance) / pairs;
    ++cohesion_steps_;
  }

  template <TdTarget target>
  int run_attempt(Env& env, int index, int max_steps, std::span<int> lengths, std::int64_t& agent_steps) {
    const int n = static_cast<int>(tables_.size());
    const Explorer x = Explorer::at_attempt(params_, index);
    const double gamma = params_.gamma;
    env.reset();
    for (int i = 0; i < n; ++i) {
      state_[i] = env.cell(i);
      lengths[i] = max_steps;
      // SARSA chooses its first action before the first step (thesis Algorithm 3.5)
      if constexpr (target == TdTarget::sarsa) action_[i] = select_action(tables_[i].row(state_[i]), x, rngs_[i]);
    }
    while (env.searching_count() > 0 && env.steps() < max_steps) {
      for (int i = 0; i < n; ++i) {
        was_searching_[i] = env.searching(i);
        if constexpr (target == TdTarget::q_max)
          if (was_searching_[i]) action_[i] = select_action(tables_[i].row(state_[i]), x, rngs_[i]);
      }
      env.step(action_, out_);
      if (n > 1) add_cohesion(env);
      for (int i = 0; i < n; ++i) {
        if (!was_searching_[i]) continue;
        ++agent_steps;
        QTable& t = tables_[i];
        const AgentStep& o = out_[i];
        // the bootstrap term: none at the goal, else the max (Q) or the next action (SARSA)
        double bootstrap = 0.0;
        [[maybe_unused]] Action next = Action::up;
        if (o.arrived) {
          lengths[i] = env.steps();
        } else if constexpr (target == TdTarget::sarsa) {
          next = select_action(t.row(o.cell), x, rngs_[i]);
          bootstrap = t.at(o.cell, next);
        } else {
          bootstrap = max_value(t.row(o.cell));
        }
        const int k = state_[i] * kActionCount + static_cast<int>(action_[i]);
        t.q[k] += rate(t, k) * (o.reward + gamma * bootstrap - t.q[k]);
        if constexpr (target == TdTarget::sarsa) action_[i] = next;
        state_[i] = o.cell;
      }
    }
    return env.searching_count() == 0 ? env.steps() : max_steps;
  }

  AlgorithmDef algo_;
  LearnParams params_;
  std::vector<QTable> tables_;
  std::vector<Rng> rngs_;
  std::vector<int> state_;
  std::vector<Action> action_;
  std::vector<AgentStep> out_;
  std::vector<std::uint8_t> was_searching_;
  double cohesion_sum_ = 0.0;
  std::int64_t cohesion_steps_ = 0;
};

}  // namespace swarmnav
