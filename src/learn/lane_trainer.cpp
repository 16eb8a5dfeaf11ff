#include "learn/lane_trainer.hpp"

#include <hwy/targets.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/action_mask.hpp"
#include "core/grid_env.hpp"
#include "core/numerical_error.hpp"
#include "core/rng.hpp"
#include "core/world_def.hpp"
#include "learn/exploration.hpp"
#include "learn/lane_data.hpp"
#include "learn/loop_free_path.hpp"
#include "learn/swarm.hpp"
#include "learn/trainer.hpp"

namespace swarmnav {

using lanes::kLanes;
static_assert(kLaneWidth == kLanes);

namespace {
// each target by its name and Highway's bit
struct TargetName {
  SimdTarget target;
  std::string_view name;
  std::int64_t bit;
};
constexpr TargetName kTargets[] = {{SimdTarget::avx512, "avx512", HWY_AVX3},
                                   {SimdTarget::avx2, "avx2", HWY_AVX2},
                                   {SimdTarget::sse4, "sse4", HWY_SSE4},
                                   {SimdTarget::portable, "portable", HWY_BASELINE_SCALAR}};
}  // namespace

std::int64_t highway_bit(SimdTarget t) {
  for (const TargetName& n : kTargets)
    if (n.target == t) return n.bit;
  return 0;  // best
}

std::string_view simd_target_name(SimdTarget t) {
  for (const TargetName& n : kTargets)
    if (n.target == t) return n.name;
  return "best";
}

std::optional<SimdTarget> parse_simd_target(std::string_view name) {
  if (name == "best") return SimdTarget::best;
  for (const TargetName& n : kTargets)
    if (n.name == name) return n.target;
  return std::nullopt;
}

std::vector<SimdTarget> simd_targets_here() {
  std::vector<SimdTarget> here;
  for (const TargetName& n : kTargets)
    if ((lanes::kernel_targets() & n.bit) != 0) here.push_back(n.target);
  return here;
}

SimdTarget resolve_simd_target(SimdTarget t) {
  const std::vector<SimdTarget> here = simd_targets_here();
  for (SimdTarget h : here)
    if (h == t) return t;
  return here.front();
}

bool lanes_pay_off(SimdTarget target, const AlgorithmDef& algo, int agents) {
  switch (resolve_simd_target(target)) {
    case SimdTarget::avx512: return true;
    // the counts measured (bench/RESULTS.md): with four agents the field's step, eight a step
    // on four-lane vectors, outweighs the lanes (Phe-SARSA 0.90x); the others 1.02-1.10x
    case SimdTarget::avx2: return agents <= 2 || (agents <= 4 && !algo.pheromone);
    default: return false;
  }
}

std::size_t lane_unit_runs(int runs, int threads) {
  const std::size_t per_thread =
      (static_cast<std::size_t>(runs) + static_cast<std::size_t>(threads) - 1) / static_cast<std::size_t>(threads);
  const std::size_t loads = (per_thread + kLaneWidth - 1) / kLaneWidth;
  return std::max<std::size_t>(loads, 1) * kLaneWidth;
}

bool lane_trainer_supports(const GridModel& model, const AlgorithmDef& algo, const LearnParams& params, int agents) {
  if (algo.learner != Learner::table) return false;
  // the lanes learn the thesis's one-step methods on the cell: memory, the goal and traces are Trainer's
  if (params.observation != Observation::cell || params.trace_decay != 0.0) return false;
  // Phe-Q's four beliefs per agent step are 24 loads by lane: with one or two agents the
  // lanes still win, with more the field's step is too small a share to pay for them (16 runs
  // x 1000 attempts, one core, min of 3: 1 agent III(b)/IV(b) 1.4x, 2 agents III(a)/IV(b)
  // 1.1-1.2x, 4 agents III(b) 0.84x); train_in_lanes takes Phe-Q for any count (tested)
  if (algo.pheromone && algo.target == TdTarget::q_max && agents > 2) return false;
  const AlphaSchedule rate = algo.pheromone ? params.phe_alpha_schedule : params.alpha_schedule;
  if (params.exploration != Exploration::epsilon_greedy || rate != AlphaSchedule::constant) return false;
  // a deposit that is not finite is Trainer's to report; a field's level indices must fit
  // kHoodBits (the padded grid, two lines of slack: see PheromoneField)
  if (algo.pheromone && !(std::isfinite(params.pheromone.search) && std::isfinite(params.pheromone.nest))) return false;
  if (algo.pheromone && (model.grid.n + 4) * (model.grid.n + 4) >= (1 << lanes::kHoodBits)) return false;
  if (model.agents_block || model.own_goals() || model.goal_motion == GoalMotion::per_step) return false;
  if (agents < 1 || agents > lanes::kMaxAgents || model.mover_starts.size() > lanes::kMaxMovers) return false;
  return true;
}

namespace lanes {

void redo_choice(LaneData& d, int agent, unsigned lanes, const double* q, const Lanes<std::int64_t>& row,
                 Lanes<std::int64_t>& action) {
  for (; lanes != 0; lanes &= lanes - 1) {
    const int l = __builtin_ctz(lanes);
    Rng rng = Rng::resumed(d.agent_rng[agent].lane(l));
    const Explorer x{Exploration::epsilon_greedy, d.epsilon[l], 1.0};
    action[l] = static_cast<std::int64_t>(select_action(q + row[l], x, rng));
    d.agent_rng[agent].set_lane(l, rng.state());
  }
}

void redo_mover(LaneData& d, int mover, unsigned lanes, const Lanes<std::int64_t> (&candidates)[4],
                const Lanes<std::int64_t>& open) {
  for (; lanes != 0; lanes &= lanes - 1) {
    const int l = __builtin_ctz(lanes);
    Rng rng = Rng::resumed(d.mover_rng[mover].lane(l));
    const auto mask = static_cast<ActionMask>(open[l]);
    d.mover[mover][l] = candidates[mask_member(mask, rng.below(mask_size(mask)))][l];
    d.mover_rng[mover].set_lane(l, rng.state());
  }
}

void lay_home(LaneData& d, int agent, unsigned lanes, const Lanes<std::int64_t>& cell, double nest) {
  for (; lanes != 0; lanes &= lanes - 1) {
    const int l = __builtin_ctz(lanes);
    PheromoneField& field = *d.field[l];
    follow_last_exits(d.path_exit + d.path_base[agent][l], static_cast<std::size_t>(field.grid().cell_count()),
                      d.start[agent], cell[l], [&](std::int64_t c) { field.deposit(static_cast<int>(c), nest); });
  }
}

void step_fields(LaneData& d, unsigned lanes) {
  for (; lanes != 0; lanes &= lanes - 1) {
    const int l = __builtin_ctz(lanes);
    d.field[l]->step();
    d.levels[l] = reinterpret_cast<std::intptr_t>(d.field[l]->level_data());
  }
}

namespace {

// the scalar side: lanes take runs, start and end attempts and runs, and keep the logs
class LaneDriver {
 public:
  LaneDriver(const GridModel& model, const AlgorithmDef& algo, const LearnParams& params, int agents,
             std::uint64_t seed, int attempts, int max_steps, const StopFlag* stop, int field_every, int evaluate_every,
             SimdTarget target)
      : target_(target),
        kernel_(step_kernel(highway_bit(target))),
        grid_(model),
        algo_(algo),
        params_(params),
        seed_(seed),
        attempts_(attempts),
        stop_(stop),
        field_every_(field_every),
        evaluate_every_(evaluate_every),
        score_walks_(score_walks(model, agents, max_steps)),
        starts_(model.start_cells(agents)),
        data_(std::make_unique<LaneData>()) {
    LaneModel& m = model_;
    m.agents = agents;
    m.movers = static_cast<int>(model.mover_starts.size());
    m.cells = model.state_count();
    m.max_steps = max_steps;
    m.sarsa = algo.target == TdTarget::sarsa;
    m.alpha = params.alpha;
    m.gamma = params.gamma;
    m.step_reward = model.rewards.step;
    m.collision_reward = model.rewards.collision;
    m.goal_reward = model.rewards.goal;
    m.next.assign(model.next.begin(), model.next.end());
    m.mover_next.assign(model.mover_next.begin(), model.mover_next.end());
    m.n = model.grid.n;
    set_up_boards(model);
    if (algo.pheromone) set_up_fields();
    if (algo.swarm) {
      m.score_attempts = params.swarm.score == SwarmScore::attempt;
      m.score_discount = params.swarm.d;
    }
    table_size_ = static_cast<std::size_t>(m.cells) * kActionCount;
    q_.assign(table_size_ * kLanes * agents, params.q_init);
    // every lane holds valid cells and actions from the start, so that an idle lane's gathers
    // stay inside the tables
    LaneData& d = *data_;
    for (int l = 0; l < kLanes; ++l) {
      for (int i = 0; i < agents; ++i) {
        d.cell[i][l] = d.state[i][l] = starts_[i];
        d.table[i][l] = static_cast<std::int64_t>(table_offset(l, i));
      }
      for (int j = 0; j < m.movers; ++j) d.mover[j][l] = model.mover_starts[j];
    }
  }

  std::vector<LaneRun> train(std::span<const int> runs) {
    runs_ = runs;
    out_.assign(runs.size(), {});
    for (int l = 0; l < kLanes; ++l) take_run(l);
    LaneData& d = *data_;
    while (any_live()) {
      const unsigned ended = kernel_(model_, d, q_.data());
      if (d.bad_lane >= 0) throw NumericalError(failure());
      for (unsigned e = ended; e != 0; e &= e - 1) end_attempt(__builtin_ctz(e));
    }
    return std::move(out_);
  }

 private:
  // what the kernel reads of a PheromoneField (every lane's alike): each cell's level index,
  // and N_a packed, its indices and their count (a missing cell's index is 0, a present one's
  // never), whose scale the kernel takes from scale_of_count; and the paths' arrays
  void set_up_fields() {
    LaneModel& m = model_;
    const PheromoneField field(grid_.grid, grid_.fixed_blocked, params_.pheromone);
    m.pheromone = true;
    for (int c = 0; c < m.cells; ++c) {
      m.level_of_cell.push_back(field.level_index(c));
      for (Action a : kActions) {
        std::int64_t packed = 0, count = 0;
        for (int j = 0; j < PheromoneField::kHood; ++j) {
          const int index = field.hood(c, a)[static_cast<std::size_t>(j)];
          packed |= std::int64_t{index} << (kHoodBits * j);
          count += index != 0;
        }
        m.hood_packed.push_back(packed | count << (kHoodBits * PheromoneField::kHood));
        m.scale_of_count[count] = field.hood_scale(c, a);
      }
    }
    m.search = params_.pheromone.search;
    m.nest = params_.pheromone.nest;
    m.cap = field.cap();
    // LoopFreePath::restart needs nothing of the arrays: the start alone
    path_exit_.assign(static_cast<std::size_t>(kLanes) * m.agents * m.cells, 0);
    LaneData& d = *data_;
    d.path_exit = path_exit_.data();
    for (int i = 0; i < m.agents; ++i) d.start[i] = starts_[i];
    for (int l = 0; l < kLanes; ++l) {
      for (int i = 0; i < m.agents; ++i) d.path_base[i][l] = (std::int64_t{l} * m.agents + i) * m.cells;
      // a field in every lane, a lane that never takes a run included: its gathers read it
      new_field(l);
    }
  }

  void new_field(int l) {
    LaneData& d = *data_;
    fields_[l].emplace(grid_.grid, grid_.fixed_blocked, params_.pheromone, highway_bit(target_));
    d.field[l] = &*fields_[l];
    d.levels[l] = reinterpret_cast<std::intptr_t>(d.field[l]->level_data());
  }

  // the move tables as bits, where the grid is small enough and every open move is a unit step
  void set_up_boards(const GridModel& model) {
    LaneModel& m = model_;
    if (m.cells * kActionCount > 512) return;
    const std::int64_t delta[kActionCount] = {m.n, -m.n, -1, 1};
    std::copy_n(delta, kActionCount, m.delta);
    for (unsigned open = 0; open < 16; ++open)
      for (std::uint32_t k = 0; k < kActionCount; ++k)
        m.steps_by_open[open] |= (delta[mask_member(open, k)] + m.n) << (16 * k);
    const auto set = [&](std::int64_t* board, int to, int cell, int a, int closed) {
      if (to == closed) return true;
      board[(cell * kActionCount + a) / 64] |= std::int64_t{1} << ((cell * kActionCount + a) % 64);
      return to == cell + delta[a];
    };
    bool unit_steps = true;
    for (int c = 0; c < m.cells; ++c)
      for (int a = 0; a < kActionCount; ++a) {
        unit_steps = set(m.agent_board, model.next[c * kActionCount + a], c, a, kNoCell) && unit_steps;
        for (int j = 0; j < m.movers; ++j)
          unit_steps = set(m.mover_board[j], model.mover_moves(j, c)[a], c, a, m.cells) && unit_steps;
      }
    m.bit_boards = unit_steps;
  }

  bool any_live() const {
    for (int l = 0; l < kLanes; ++l)
      if (data_->live[l] != 0) return true;
    return false;
  }

  std::size_t table_offset(int lane, int agent) const {
    return (static_cast<std::size_t>(lane) * model_.agents + agent) * table_size_;
  }

  // the next run into lane l, with its streams (those of Trainer and GridEnv) and fresh tables
  void take_run(int l) {
    LaneData& d = *data_;
    if (next_run_ >= runs_.size()) {
      d.live[l] = 0;
      return;
    }
    slot_[l] = next_run_++;
    const auto run = static_cast<std::uint64_t>(runs_[slot_[l]]);
    for (int i = 0; i < model_.agents; ++i) {
      d.agent_rng[i].set_lane(l, stream_rng(seed_, run, stream::agent(i)).state());
      std::fill_n(q_.begin() + static_cast<std::ptrdiff_t>(table_offset(l, i)), table_size_, params_.q_init);
    }
    for (int j = 0; j < model_.movers; ++j)
      d.mover_rng[j].set_lane(l, stream_rng(seed_, run, stream::obstacle(j)).state());
    goal_rng_[l] = stream_rng(seed_, run, stream::goal);
    if (model_.pheromone) new_field(l);
    if (algo_.swarm) swarms_[l].emplace(model_.agents, model_.cells, params_.swarm);
    d.agent_steps[l] = d.cohesion_steps[l] = d.arrivals[l] = 0;
    d.cohesion_sum[l] = 0.0;
    RunLog& log = out_[slot_[l]].log;
    log.agents = model_.agents;
    log.makespan.resize(attempts_);
    log.agent_length.resize(static_cast<std::size_t>(attempts_) * model_.agents);
    attempt_[l] = 0;
    start_attempt(l);
  }

  // GridEnv::reset and the start of Trainer::run_attempt, for lane l
  void start_attempt(int l) {
    throw_if_stopped(stop_);
    LaneData& d = *data_;
    d.epsilon[l] = Explorer::at_attempt(params_, attempt_[l]).epsilon;
    d.explore_below[l] = explore_below(d.epsilon[l]);
    d.steps[l] = 0;
    for (int j = 0; j < model_.movers; ++j) d.mover[j][l] = grid_.mover_starts[j];
    const auto& band = grid_.goal_cells;
    d.goal[l] = grid_.goal_motion == GoalMotion::fixed
                    ? band.front()
                    : band[goal_rng_[l].below(static_cast<std::uint32_t>(band.size()))];
    const Explorer x = Explorer::at_attempt(params_, attempt_[l]);
    if (model_.pheromone)
      d.xi[l] = params_.xi.at(params_.xi_of == XiBasis::attempts ? attempt_[l] : static_cast<double>(d.arrivals[l]));
    for (int i = 0; i < model_.agents; ++i) {
      d.cell[i][l] = d.state[i][l] = starts_[i];
      d.searching[i][l] = -1;
      d.length[i][l] = model_.max_steps;
      d.score[i][l] = 0.0;
      if (!model_.sarsa) continue;
      // SARSA chooses its first action before the first step
      Rng rng = Rng::resumed(d.agent_rng[i].lane(l));
      d.action[i][l] =
          static_cast<std::int64_t>(select_action(&q_[table_offset(l, i) + starts_[i] * kActionCount], x, rng));
      d.agent_rng[i].set_lane(l, rng.state());
    }
    d.live[l] = -1;
  }

  // the attempt's makespan and lengths into the log; then the next attempt, or the next run
  void end_attempt(int l) {
    LaneData& d = *data_;
    RunLog& log = out_[slot_[l]].log;
    const int k = attempt_[l];
    bool all_arrived = true;
    for (int i = 0; i < model_.agents; ++i) {
      all_arrived = all_arrived && d.searching[i][l] == 0;
      log.agent_length[static_cast<std::size_t>(k) * model_.agents + i] = static_cast<int>(d.length[i][l]);
    }
    log.makespan[k] = all_arrived ? static_cast<int>(d.steps[l]) : model_.max_steps;
    if (algo_.swarm && (k + 1) % params_.swarm.every == 0) exchange(l);
    if (model_.pheromone && field_every_ > 0 && runs_[slot_[l]] == 0 && (k + 1) % field_every_ == 0)
      log.pheromone.push_back({k + 1, fields_[l]->levels()});
    if (evaluates_after(k, evaluate_every_)) log.evaluation.push_back(evaluate(l));
    if (++attempt_[l] < attempts_) return start_attempt(l);
    end_run(l);
    take_run(l);
  }

  // Trainer::exchange for lane l: its tables and streams out of the lanes, through Swarm, back
  void exchange(int l) {
    LaneData& d = *data_;
    const int n = model_.agents;
    std::vector<QTable> tables = lane_tables(l);
    std::vector<Rng> rngs;
    std::vector<Score> scores(n);
    for (int i = 0; i < n; ++i) {
      rngs.push_back(Rng::resumed(d.agent_rng[i].lane(l)));
      scores[i].value = d.score[i][l];
    }
    swarm_exchange(*swarms_[l], params_.swarm, scratch(), std::span<QTable>(tables), Observer{}, score_walks_,
                   static_cast<int>(d.goal[l]), std::span<Score>(scores), std::span<Rng>(rngs));
    for (int i = 0; i < n; ++i) {
      std::copy_n(tables[i].q.begin(), table_size_, q_.begin() + static_cast<std::ptrdiff_t>(table_offset(l, i)));
      d.agent_rng[i].set_lane(l, rngs[i].state());
    }
  }

  // lane l's agents' tables, out of the lanes
  std::vector<QTable> lane_tables(int l) const {
    std::vector<QTable> tables(model_.agents, QTable(model_.cells, 0.0, false));
    for (int i = 0; i < model_.agents; ++i)
      std::copy_n(q_.begin() + static_cast<std::ptrdiff_t>(table_offset(l, i)), table_size_, tables[i].q.begin());
    return tables;
  }

  // an env of the lanes' world for greedy walks (they reset it and freeze its obstacles)
  GridEnv& scratch() {
    if (!scratch_) scratch_.emplace(grid_, model_.agents, seed_, 0);
    return *scratch_;
  }

  // a point of lane l's evaluation curve: Trainer's greedy evaluation of its tables as they
  // are, the obstacles frozen (so any env of the lanes' world walks them alike)
  double evaluate(int l) {
    RunLog walked;
    greedy_evaluation(scratch(), lane_tables(l), model_.max_steps, walked);
    return evaluation_point(walked);
  }

  void end_run(int l) {
    const LaneData& d = *data_;
    LaneRun& out = out_[slot_[l]];
    out.log.agent_steps = d.agent_steps[l];
    out.tables = lane_tables(l);
    for (const QTable& t : out.tables)
      for (double v : t.q) out.log.q_abs_max = std::max(out.log.q_abs_max, std::abs(v));
    if (model_.agents > 1) {
      out.log.cohesion_sum = d.cohesion_sum[l];
      out.log.cohesion_steps = d.cohesion_steps[l];
    }
  }

  // Trainer's message for a Q value gone non-finite (the lanes' state is the cell: no context)
  std::string failure() const {
    const LaneData& d = *data_;
    const int l = d.bad_lane;
    return q_value_failure(algo_.name, {d.bad_agent, attempt_[l], static_cast<int>(d.steps[l])},
                           grid_.grid.cell(static_cast<int>(d.bad_state)), 0, static_cast<Action>(d.bad_action),
                           d.bad_value);
  }

  SimdTarget target_;  // the kernel's and the fields'
  StepKernel kernel_;  // step_until_an_attempt_ends on the chosen target
  const GridModel& grid_;
  const AlgorithmDef& algo_;
  const LearnParams& params_;
  std::uint64_t seed_;
  int attempts_;
  const StopFlag* stop_;
  int field_every_;
  int evaluate_every_;
  ScoreWalks score_walks_;  // SwarmScore::greedy
  std::vector<int> starts_;
  LaneModel model_;
  std::size_t table_size_ = 0;
  std::vector<double> q_;  // [(lane * agents + agent) * cells * 4 + state * 4 + action]
  std::unique_ptr<LaneData> data_;
  std::span<const int> runs_;
  std::size_t next_run_ = 0;
  std::size_t slot_[kLanes] = {};  // the index into runs_ of each lane's run
  int attempt_[kLanes] = {};
  Rng goal_rng_[kLanes];
  std::optional<PheromoneField> fields_[kLanes];  // Phe-*: each lane's run's field
  std::vector<std::int64_t> path_exit_;           // Phe-*: LoopFreePath's exits, per lane and agent
  std::optional<Swarm> swarms_[kLanes];           // *-Swarm: each lane's run's swarm
  std::optional<GridEnv> scratch_;                // the greedy walks' env (swarm scores, evaluations)
  std::vector<LaneRun> out_;
};

}  // namespace
}  // namespace lanes

std::vector<LaneRun> train_in_lanes(const GridModel& model, const AlgorithmDef& algo, const LearnParams& params,
                                    int agents, std::uint64_t seed, std::span<const int> runs, int attempts,
                                    int max_steps, const StopFlag* stop, int field_every, int evaluate_every,
                                    SimdTarget target) {
  lanes::LaneDriver driver(model, algo, params, agents, seed, attempts, max_steps, stop, field_every, evaluate_every,
                           target);
  return driver.train(runs);
}

}  // namespace swarmnav
