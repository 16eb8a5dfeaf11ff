// Trainer<Env>: independent tabular learners, one Q table and one random stream per agent,
// composed from a TD target (Q-max or SARSA), an optional pheromone belief shared by the
// agents, and an optional swarm exchange of Q tables, on any env that keeps the StepEnv
// contract (core/step_env.hpp).
// A state is what the agents observe (learn/observation.hpp); the pheromone field and the
// loop-free paths stay on cells. With trace_decay > 0 the one-step update becomes SARSA(lambda)
// or Watkins's Q(lambda) with replacing traces (learn/traces.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/grid_env.hpp"
#include "core/numerical_error.hpp"
#include "core/optimum.hpp"
#include "core/rng.hpp"
#include "core/step_env.hpp"
#include "core/world_def.hpp"
#include "learn/algorithm.hpp"
#include "learn/attempt_loop.hpp"
#include "learn/cohesion.hpp"
#include "learn/evaluate.hpp"
#include "learn/exploration.hpp"
#include "learn/loop_free_path.hpp"
#include "learn/observation.hpp"
#include "learn/params.hpp"
#include "learn/pheromone.hpp"
#include "learn/q_table.hpp"
#include "learn/run_log.hpp"
#include "learn/swarm.hpp"
#include "learn/traces.hpp"

namespace swarmnav {

// what the swarm exchange's greedy scores walk to (docs/semantics.md §8): the attempt's goal,
// up to the step cap; over a goal band every band cell, each walk capped at twice the band's
// largest optimum, so that every table is scored on the same goals
struct ScoreWalks {
  std::vector<int> band;  // empty: the attempt's goal alone
  int cap = 0;
};

inline ScoreWalks score_walks(const GridModel& model, int agents, int max_steps) {
  if (model.goal_cells.size() < 2 || model.own_goals()) return {{}, max_steps};
  int longest = 0;
  for (const GoalOptimum& o : optimal_makespans(model, agents)) longest = std::max(longest, o.length);
  return {model.goal_cells, std::min(max_steps, 2 * longest)};
}

// where a Q value went non-finite, for NumericalError, the scalar trainer's and the lanes' alike:
// "<algorithm>, agent i, attempt k, step t: Q(cell[ in context c], action) became v"
struct FailurePoint {
  int agent = 0, attempt = 0, step = 0;
};
inline std::string q_value_failure(std::string_view algo, FailurePoint at, Cell cell, int context, Action action,
                                   double value) {
  std::string m(algo);
  m += ", agent " + std::to_string(at.agent) + ", attempt " + std::to_string(at.attempt) + ", step ";
  m += std::to_string(at.step) + ": Q(" + to_string(cell);
  if (context > 0) m += " in context " + std::to_string(context);
  m += ", " + std::string(action_name(action)) + ") became " + number_text(value);
  return m;
}

// the swarm exchange's SwarmScore::greedy: every agent's score E of its greedy walks from the
// start, obstacles frozen, towards `goal` (the goal of the attempt just made) or, over a band,
// the mean of its scores over every band cell
template <StepEnv Env>
void greedy_scores(Env& env, std::span<const QTable> tables, const Observer& observer, const ScoreWalks& walks,
                   int goal, double d, std::span<Score> scores) {
  const int n = static_cast<int>(tables.size());
  const TablePolicy policy{tables, observer};
  const int horizon = std::min(walks.cap, greedy_horizon(env, walks.cap, true, walk_states(policy, env)));
  std::vector<Action> actions(tables.size(), Action::up);
  std::vector<AgentStep> out(tables.size());
  std::vector<Flag> searching(tables.size());
  std::vector<Score> walk(tables.size());
  std::vector<double> total(tables.size(), 0.0);
  const std::span<const int> goals =
      walks.band.empty() ? std::span<const int>(&goal, 1) : std::span<const int>(walks.band);
  for (int g : goals) {
    env.reset_frozen(g);
    for (Score& s : walk) s = {};
    while (env.searching_count() > 0 && env.steps() < horizon) {
      for (int i = 0; i < n; ++i) searching[i] = env.searching(i);
      policy(env, std::span<Action>(actions));
      env.step(actions, out);
      for (int i = 0; i < n; ++i)
        if (searching[i]) walk[i].add(out[i].reward, d);
    }
    for (int i = 0; i < n; ++i) total[i] += walk[i].value;
  }
  for (int i = 0; i < n; ++i) scores[i].value = total[i] / static_cast<double>(goals.size());
}

// *-Swarm's exchange (thesis eqs. 5.1-5.3), the scalar trainer's and the lanes' alike: every
// agent scored (`scores` holds its attempt's E, replaced by its greedy walks' under
// SwarmScore::greedy), then Swarm::exchange with R1 and R2 from each agent's stream
template <StepEnv Env>
void swarm_exchange(Swarm& swarm, const SwarmParams& params, Env& env, std::span<QTable> tables,
                    const Observer& observer, const ScoreWalks& walks, int goal, std::span<Score> scores,
                    std::span<Rng> rngs) {
  if (params.score == SwarmScore::greedy) greedy_scores(env, tables, observer, walks, goal, params.d, scores);
  std::vector<double> values(scores.size());
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = scores[i].value;
  swarm.exchange(tables, values, rngs);
}

template <StepEnv Env>
class Trainer {
 public:
  Trainer(const AlgorithmDef& algo, const LearnParams& params, int agents, const GridModel& model, std::uint64_t seed,
          std::uint64_t run)
      : algo_(algo),
        params_(params),
        alpha_schedule_(algo.pheromone ? params.phe_alpha_schedule : params.alpha_schedule),
        observer_(params.observation, model) {
    const int states = observer_.states();
    for (int i = 0; i < agents; ++i) {
      tables_.emplace_back(states, params.q_init, alpha_schedule_ == AlphaSchedule::visits);
      rngs_.push_back(stream_rng(seed, run, stream::agent(i)));
      paths_.emplace_back(model.state_count());
      if (params.trace_decay > 0.0) traces_.emplace_back(states);
    }
    state_.resize(agents);
    cell_.resize(agents);
    action_.resize(agents);
    out_.resize(agents);
    was_searching_.resize(agents);
    entered_.resize(agents);
    score_.resize(agents);
    if (algo.swarm) swarm_.emplace(agents, states, params.swarm);
    score_attempts_ = algo.swarm && params.swarm.score == SwarmScore::attempt;
  }

  // one attempt from reset to the last arrival or the cap; lengths[i] gets agent i's steps
  int attempt(Env& env, int index, int max_steps, std::span<int> lengths, std::int64_t& agent_steps) {
    if (algo_.pheromone && !field_) field_.emplace(env.model().grid, env.model().fixed_blocked, params_.pheromone);
    if (tables_.size() > 1 && !cohesion_) cohesion_.emplace(env.model().grid);
    // the thesis's learners (the cell, one step) apart: their step loop keeps none of the rest
    const bool plain = observer_.kind() == Observation::cell && traces_.empty();
    const int steps = plain ? attempt_of<true>(env, index, max_steps, lengths, agent_steps)
                            : attempt_of<false>(env, index, max_steps, lengths, agent_steps);
    if (swarm_ && (index + 1) % params_.swarm.every == 0) exchange(env, max_steps);
    return steps;
  }

  // a whole run: `attempts` attempts with learning carried over; with `field_every` > 0 and
  // a pheromone field, the field is recorded after every field_every-th attempt; after(k) after
  // attempt k (an evaluation curve's walks)
  template <class After = NoHook>
  void train(Env& env, int attempts, int max_steps, RunLog& log, int field_every = 0, const StopFlag* stop = nullptr,
             After after = {}) {
    run_attempts(*this, env, static_cast<int>(tables_.size()), attempts, max_steps, log, stop, [&](int k) {
      if (field_ && field_every > 0 && (k + 1) % field_every == 0) log.pheromone.push_back({k + 1, field_->levels()});
      after(k);
    });
    for (const QTable& t : tables_)
      for (double v : t.q) log.q_abs_max = std::max(log.q_abs_max, std::abs(v));
    if (cohesion_) {
      log.cohesion_sum = cohesion_->sum();
      log.cohesion_steps = cohesion_->steps();
    }
  }

  std::span<const QTable> tables() const { return tables_; }
  std::span<QTable> tables() { return tables_; }
  const Observer& observer() const { return observer_; }
  const PheromoneField* field() const { return field_ ? &*field_ : nullptr; }
  const Swarm* swarm() const { return swarm_ ? &*swarm_ : nullptr; }

 private:
  // the 1/(1 + n) rate of a visit-counting schedule, counting this visit
  static double visit_rate(QTable& t, int k) {
    std::uint32_t& n = t.visits[k];
    const double a = 1.0 / (1.0 + static_cast<double>(n));
    n += n != UINT32_MAX;  // saturate: a wrap would reset the rate to 1
    return a;
  }

  // the bootstrap value of s' (on `cell`) for the target: max_a' (Q + xi B) or Q(s', a') + xi B(s', a')
  template <TdTarget target, bool phe>
  double bootstrap(const QTable& t, int s, int cell, Action next, double xi) const {
    const double* row = t.row(s);
    if constexpr (!phe) {
      if constexpr (target == TdTarget::sarsa)
        return row[static_cast<int>(next)];
      else
        return max_value(row);
    } else if constexpr (target == TdTarget::sarsa) {
      return row[static_cast<int>(next)] + xi * field_->belief(cell, next);
    } else {
      double best = row[0] + xi * field_->belief(cell, Action::up);
      for (int a = 1; a < kActionCount; ++a) {
        const double v = row[a] + xi * field_->belief(cell, static_cast<Action>(a));
        best = v > best ? v : best;
      }
      return best;
    }
  }

  template <bool plain>
  int attempt_of(Env& env, int index, int max_steps, std::span<int> lengths, std::int64_t& agent_steps) {
    const bool sarsa = algo_.target == TdTarget::sarsa;
    if (algo_.pheromone)
      return sarsa ? run_attempt<TdTarget::sarsa, true, plain>(env, index, max_steps, lengths, agent_steps)
                   : run_attempt<TdTarget::q_max, true, plain>(env, index, max_steps, lengths, agent_steps);
    return sarsa ? run_attempt<TdTarget::sarsa, false, plain>(env, index, max_steps, lengths, agent_steps)
                 : run_attempt<TdTarget::q_max, false, plain>(env, index, max_steps, lengths, agent_steps);
  }

  // `plain`: the state is the cell and the update one step (observation cell, trace_decay 0)
  template <TdTarget target, bool phe, bool plain>
  int run_attempt(Env& env, int index, int max_steps, std::span<int> lengths, std::int64_t& agent_steps) {
    const int n = static_cast<int>(tables_.size());
    const Explorer x = Explorer::at_attempt(params_, index);
    const double gamma = params_.gamma, d = params_.swarm.d, alpha = params_.alpha;
    const bool constant_rate = alpha_schedule_ == AlphaSchedule::constant, score_attempts = score_attempts_;
    const bool traced = !plain && !traces_.empty();
    [[maybe_unused]] const double xi =
        phe ? params_.xi.at(params_.xi_of == XiBasis::attempts ? index : static_cast<double>(arrivals_)) : 0.0;
    // the per-agent arrays through locals: a store of a Q value or a reward may alias any
    // double member, and the compiler would reload every member after it
    QTable* tables = tables_.data();
    Rng* rngs = rngs_.data();
    int* state = state_.data();
    int* cell = cell_.data();
    Action* action = action_.data();
    AgentStep* out = out_.data();
    Flag* was_searching = was_searching_.data();
    Score* score = score_.data();
    std::int64_t steps_taken = 0, arrivals = 0;
    env.reset();
    for (int i = 0; i < n; ++i) {
      cell[i] = env.cell(i);
      state[i] = plain ? cell[i] : observer_.state(cell[i], env.goal_of(i), kNoPreviousAction);
      lengths[i] = max_steps;
      score[i] = {};
      if (traced) traces_[i].clear();
      if constexpr (phe) paths_[i].restart(cell[i]);
      // SARSA chooses its first action before the first step (thesis Algorithm 3.5)
      if constexpr (target == TdTarget::sarsa) action[i] = select_action(tables[i].row(state[i]), x, rngs[i]);
    }
    // the step's phases, named as the lanes' kernel names its own (lane_step.cpp), written in one
    // loop (the same phases as lambdas measured 5-10 % slower: GCC no longer kept the locals in
    // registers across them)
    while (env.searching_count() > 0 && env.steps() < max_steps) {
      // select_actions: Q-learning chooses each searching agent's action from the row of its state
      for (int i = 0; i < n; ++i) {
        was_searching[i] = env.searching(i);
        if constexpr (target == TdTarget::q_max)
          if (was_searching[i]) {
            const double* row = tables[i].row(state[i]);
            action[i] = select_action(row, x, rngs[i]);
            // Watkins's Q(lambda): an exploratory action ends the credit of what came before
            if (traced && row[static_cast<int>(action[i])] < max_value(row)) traces_[i].clear();
          }
      }
      env.step(action_, out_);             // move_agents_shared (or _blocking), move_obstacles
      if (cohesion_) cohesion_->add(env);  // measure_cohesion
      // update_tables: every agent that searched learns from its step (SARSA choosing its next action first)
      for (int i = 0; i < n; ++i) {
        if (!was_searching[i]) continue;
        ++steps_taken;
        QTable& t = tables[i];
        const AgentStep& o = out[i];
        if (score_attempts) score[i].add(o.reward, d);
        const int next_state = plain ? o.cell : observer_.state(o.cell, env.goal_of(i), remembered(action[i]));
        // the bootstrap term: none at the goal, else the max (Q) or the next action (SARSA)
        double boot = 0.0;
        [[maybe_unused]] Action next = Action::up;
        if (o.arrived) {
          lengths[i] = env.steps();
          ++arrivals;
        } else {
          if constexpr (target == TdTarget::sarsa) next = select_action(t.row(next_state), x, rngs[i]);
          boot = bootstrap<target, phe>(t, next_state, o.cell, next, xi);
        }
        const int k = state[i] * kActionCount + static_cast<int>(action[i]);
        const double rate = constant_rate ? alpha : visit_rate(t, k);
        if (traced) {
          credit_traces(env, i, index, k, o.reward + gamma * boot - t.q[k], rate);
        } else {
          // checked before it is stored: a NaN or an infinity never enters the table
          const double updated = t.q[k] + rate * (o.reward + gamma * boot - t.q[k]);
          require_finite(updated, [&] { return q_failure(env, i, index, k, updated); });
          t.q[k] = updated;
        }
        if constexpr (target == TdTarget::sarsa) action[i] = next;
        if constexpr (phe) entered_[i] = o.cell != cell[i];
        cell[i] = o.cell;
        state[i] = next_state;
      }
      // lay_trails: every agent learnt against the field as the step found it; now they all
      // deposit, then the field evaporates and diffuses (so no agent sees another's trail of the
      // same step)
      if constexpr (phe) {
        for (int i = 0; i < n; ++i)
          if (was_searching[i]) lay_trail(i, out[i]);
        field_->step();
      }
    }
    agent_steps += steps_taken;
    arrivals_ += arrivals;
    return env.searching_count() == 0 ? env.steps() : max_steps;
  }

  // the TD error `delta` of entry k credited to every entry in agent i's traces, each at its
  // rate (k's `rate`; a visit-counting schedule's current 1/(1 + n) for the others), then the
  // traces decay by gamma lambda
  void credit_traces(const Env& env, int i, int attempt, int k, double delta, double rate) {
    QTable& t = tables_[i];
    Traces& e = traces_[i];
    e.replace(k);
    const double factor = params_.gamma * params_.trace_decay;
    double* q = t.q.data();
    auto store = [&](int j, double updated) {
      require_finite(updated, [&] { return q_failure(env, i, attempt, j, updated); });
      q[j] = updated;
    };
    if (alpha_schedule_ == AlphaSchedule::constant) {
      const double step = rate * delta;
      e.credit_and_decay(factor, [&](int j, double trace) { store(j, q[j] + step * trace); });
    } else {
      e.credit_and_decay(factor, [&](int j, double trace) {
        const double r = j == k ? rate : 1.0 / (1.0 + static_cast<double>(t.visits[j]));
        store(j, q[j] + r * delta * trace);
      });
    }
  }

  // where a Q value went non-finite, for NumericalError
  std::string q_failure(const Env& env, int agent, int attempt, int entry, double value) const {
    const int state = entry / kActionCount, cells = env.model().state_count();
    return q_value_failure(algo_.name, {agent, attempt, env.steps()}, env.model().grid.cell(state % cells),
                           state / cells, static_cast<Action>(entry % kActionCount), value);
  }

  // phi_s on the cell entered; on arrival phi_n along the loop-free path home, at once.
  // A refused move enters nothing: it adds +0 to the cell the agent stays on and re-enters
  // the path's last cell, which changes neither (and needs no branch, which the CPU would
  // mispredict whenever the walk hits a wall)
  void lay_trail(int i, const AgentStep& o) {
    field_->deposit(o.cell, entered_[i] ? params_.pheromone.search : 0.0);
    paths_[i].enter(o.cell);
    if (o.arrived) paths_[i].for_each([&](int c) { field_->deposit(c, params_.pheromone.nest); });
  }

  // scores every agent (its attempt, or a greedy rollout of its table) and exchanges
  void exchange(Env& env, int max_steps) {
    const bool greedy = params_.swarm.score == SwarmScore::greedy;
    if (greedy && !score_walks_) score_walks_ = score_walks(env.model(), static_cast<int>(tables_.size()), max_steps);
    const ScoreWalks none;  // scored by the attempt: no walks
    swarm_exchange(*swarm_, params_.swarm, env, tables_, observer_, greedy ? *score_walks_ : none, env.goal(), score_,
                   rngs_);
  }

  AlgorithmDef algo_;
  LearnParams params_;
  AlphaSchedule alpha_schedule_;
  std::vector<QTable> tables_;
  std::vector<Rng> rngs_;
  std::vector<LoopFreePath> paths_;
  Observer observer_;
  std::vector<Traces> traces_;  // with trace_decay > 0, one per agent
  std::vector<int> state_, cell_;
  std::vector<Action> action_;
  std::vector<AgentStep> out_;
  std::vector<Flag> was_searching_, entered_;
  std::vector<Score> score_;
  std::optional<PheromoneField> field_;
  std::optional<Swarm> swarm_;
  std::optional<ScoreWalks> score_walks_;  // SwarmScore::greedy: set at the first exchange
  bool score_attempts_ = false;
  std::int64_t arrivals_ = 0;
  std::optional<CohesionMeter> cohesion_;  // with two agents or more
};

}  // namespace swarmnav
