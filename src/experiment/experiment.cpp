#include "experiment/experiment.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>

#include "core/grid_env.hpp"
#include "core/model_env.hpp"
#include "core/numerical_error.hpp"
#include "core/optimum.hpp"
#include "core/search_optimum.hpp"
#include "experiment/parallel.hpp"
#include "io/input_error.hpp"
#include "learn/evaluate.hpp"
#include "learn/foe_q.hpp"
#include "learn/friend_q.hpp"
#include "learn/lane_trainer.hpp"
#include "learn/matrix_game.hpp"
#include "learn/metrics.hpp"
#include "learn/nash_q.hpp"
#include "learn/trainer.hpp"
#include "learn/wolf_phc.hpp"
#include "physics/physics_env.hpp"

namespace swarmnav {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// whether a learner keeps tables over joint states and joint actions
bool is_joint(const AlgorithmDef& a) {
  return a.learner == Learner::friend_q || a.learner == Learner::foe_q || a.learner == Learner::nash_q;
}

// one joint learner's table: every joint state's 16 joint actions (8 B each)
std::uint64_t joint_table_bytes(const Observer& observer) {
  const auto cells = static_cast<std::uint64_t>(observer.cells());
  return static_cast<std::uint64_t>(observer.joint_contexts()) * cells * cells * kJointActions * 8;
}

bool in_lanes(const GridModel& model, const AlgorithmDef& algo, const ExperimentParams& params,
              const RecordOptions& record) {
  const LaneOptions& lanes = record.lanes;
  return lanes.on && params.plan.env == EnvKind::grid &&
         lane_trainer_supports(model, algo, params.learn, params.plan.agents) &&
         (lanes.target != SimdTarget::best || lanes_pay_off(SimdTarget::best, algo, params.plan.agents));
}
}  // namespace

namespace {
// training and greedy evaluation of one run on any env with the step contract, the final
// evaluation on `final_env`; with a probe (another env of the run's kind, so that its walks
// never touch the training's), the greedy evaluation also after every evaluate_every-th
// attempt, one walk per goal cell: the evaluation curve (docs/semantics.md §7)
template <class Env>
void train_and_evaluate(Env& env, Env* probe, Env& final_env, const GridModel& model, const AlgorithmDef& algo,
                        const ExperimentParams& params, int run, const RecordOptions& record, RunLog& log) {
  const RunPlan& plan = params.plan;
  const auto run_index = static_cast<std::uint64_t>(run);
  const int every = probe ? plan.evaluate_every : 0;
  // the curve's walks are frozen (docs/semantics.md §7): deterministic, so cheap
  const EvaluationPlan walks = evaluation_plan(plan), curve_walks{false, 1};
  RunLog walked;  // one evaluation of the curve, reduced to its point
  const auto curve = [&](auto evaluate) {
    return [&, evaluate](int k) {
      if (!evaluates_after(k, every)) return;
      evaluate(*probe, walked, curve_walks);
      log.evaluation.push_back(evaluation_point(walked));
    };
  };
  if (algo.learner == Learner::foe_q) {
    FoeQTrainer<Env> trainer(params.learn, model, plan.seed, run_index);
    // Foe-Q's walks end with agent 0's arrival, the obstacles frozen (FoeQTrainer::evaluate)
    const auto evaluate = [&](Env& e, RunLog& into, const EvaluationPlan&) {
      trainer.evaluate(e, plan.max_steps, into);
    };
    trainer.train(env, plan.attempts, plan.max_steps, log, record.stop, curve(evaluate));
    evaluate(final_env, log, walks);
    release_solver_thread_state();  // the worker thread may end with this job
  } else if (algo.learner == Learner::friend_q || algo.learner == Learner::nash_q) {
    // the joint learners whose greedy walks play their policy()
    const auto train_joint = [&](auto& trainer) {
      const auto evaluate = [&](Env& e, RunLog& into, const EvaluationPlan& p) {
        evaluate_policy(e, trainer.policy(), plan.max_steps, into, p);
      };
      trainer.train(env, plan.attempts, plan.max_steps, log, record.stop, curve(evaluate));
      evaluate(final_env, log, walks);
    };
    if (algo.learner == Learner::friend_q) {
      FriendQTrainer<Env> trainer(params.learn, model, plan.seed, run_index);
      train_joint(trainer);
    } else {
      NashQTrainer<Env> trainer(params.learn, model, plan.seed, run_index);
      train_joint(trainer);
    }
  } else if (algo.learner == Learner::wolf_phc) {
    WolfPhcTrainer<Env> trainer(params.learn, plan.agents, model, plan.seed, run_index);
    const auto evaluate = [&](Env& e, RunLog& into, const EvaluationPlan& p) {
      greedy_evaluation(e, trainer.policy_tables(), plan.max_steps, into, trainer.observer(), p);
    };
    trainer.train(env, plan.attempts, plan.max_steps, log, record.stop, curve(evaluate));
    evaluate(final_env, log, walks);
  } else {
    Trainer<Env> trainer(algo, params.learn, plan.agents, model, plan.seed, run_index);
    const auto evaluate = [&](Env& e, RunLog& into, const EvaluationPlan& p) {
      greedy_evaluation(e, trainer.tables(), plan.max_steps, into, trainer.observer(), p);
    };
    trainer.train(env, plan.attempts, plan.max_steps, log, run == 0 ? record.pheromone_every : 0, record.stop,
                  curve(evaluate));
    evaluate(final_env, log, walks);
  }
}
}  // namespace

EvaluationPlan evaluation_plan(const RunPlan& plan) {
  return {plan.evaluation == EvaluationMode::moving, plan.evaluation_rollouts};
}

GridModel run_model(const WorldDef& world, const RunPlan& plan) {
  GridModel model = GridModel::build(world);
  model.spread_starts = plan.start_spread;
  return model;
}

RunLog run_on_grid(const GridModel& model, const AlgorithmDef& algo, const ExperimentParams& params, int run,
                   const RecordOptions& record) {
  const auto t0 = Clock::now();
  const RunPlan& plan = params.plan;
  const auto index = static_cast<std::uint64_t>(run);
  GridEnv env(model, plan.agents, plan.seed, index);
  // the walks' obstacles move under streams of their own, the final ones from a fresh env
  GridEnv probe(model, plan.agents, plan.seed, index, GridEnv::Streams::evaluation), final_env = probe;
  RunLog log;
  train_and_evaluate(env, &probe, final_env, model, algo, params, run, record, log);
  log.seconds = seconds_since(t0);
  return log;
}

namespace {
// runs first .. first + count - 1 trained side by side in lanes, then evaluated one by one;
// each run's compute time is the unit's share
void run_in_lanes(const GridModel& model, const AlgorithmDef& algo, const ExperimentParams& params, int first,
                  std::span<RunLog> logs, const RecordOptions& record) {
  const auto t0 = Clock::now();
  const RunPlan& plan = params.plan;
  std::vector<int> runs(logs.size());
  for (std::size_t r = 0; r < runs.size(); ++r) runs[r] = first + static_cast<int>(r);
  std::vector<LaneRun> trained =
      train_in_lanes(model, algo, params.learn, plan.agents, plan.seed, runs, plan.attempts, plan.max_steps,
                     record.stop, record.pheromone_every, plan.evaluate_every, record.lanes.target);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    // a fresh env of the walks' own streams, as run_on_grid's final evaluation has
    GridEnv env(model, plan.agents, plan.seed, static_cast<std::uint64_t>(runs[r]), GridEnv::Streams::evaluation);
    greedy_evaluation(env, trained[r].tables, plan.max_steps, trained[r].log, {}, evaluation_plan(plan));
  }
  const double seconds = seconds_since(t0) / static_cast<double>(runs.size());
  for (std::size_t r = 0; r < runs.size(); ++r) {
    logs[r] = std::move(trained[r].log);
    logs[r].seconds = seconds;
  }
}
}  // namespace

namespace {
TwinCounts twin_counts(const physics::PhysicsStats& s) {
  TwinCounts t;
  t.primitives = s.primitives, t.collisions = s.collisions, t.timeouts = s.timeouts, t.agreements = s.agreements;
  t.held = s.held, t.robot_contacts = s.robot_contact_events, t.glide_contacts = s.glide_contacts;
  t.robot_contact_seconds = s.robot_contact_seconds;
  return t;
}
}  // namespace

RunLog run_on_physics(const WorldDef& world, const GridModel& model, const RobotDef& robot, const AlgorithmDef& algo,
                      const ExperimentParams& params, int run, const RecordOptions& record) {
  const auto t0 = Clock::now();
  const RunPlan& plan = params.plan;
  const auto index = static_cast<std::uint64_t>(run);
  physics::PhysicsEnv env(world, model, robot, plan.agents, plan.seed, index, {}, plan.noise);
  env.set_stop(record.stop);                 // a physical attempt can take minutes: polled every primitive
  std::optional<physics::PhysicsEnv> probe;  // a second Bullet world, only for an evaluation curve
  if (plan.evaluate_every > 0) {
    probe.emplace(world, model, robot, plan.agents, plan.seed, index, physics::PrimitiveParams{}, plan.noise);
    probe->set_stop(record.stop);
  }
  RunLog log;
  train_and_evaluate(env, probe ? &*probe : nullptr, env, model, algo, params, run, record, log);
  log.twin = twin_counts(env.stats());
  if (probe) log.twin->add(twin_counts(probe->stats()));
  log.seconds = seconds_since(t0);
  return log;
}

RunLog run_on_model(const GridModel& model, const TransitionModel& transitions, const AlgorithmDef& algo,
                    const ExperimentParams& params, int run, const RecordOptions& record) {
  const auto t0 = Clock::now();
  ModelEnv env(model, transitions, params.plan.agents, params.plan.seed, static_cast<std::uint64_t>(run));
  ModelEnv probe(model, transitions, params.plan.agents, params.plan.seed, static_cast<std::uint64_t>(run));
  RunLog log;
  train_and_evaluate(env, &probe, env, model, algo, params, run, record, log);
  log.seconds = seconds_since(t0);
  return log;
}

std::uint64_t estimated_bytes(const WorldDef& world, const ExperimentParams& params, int threads,
                              const RecordOptions& record) {
  std::vector<const AlgorithmDef*> algos;
  resolve_algorithms(params.plan.algo, params.plan.agents, algos);
  const GridModel model = run_model(world, params.plan);
  const Observer observer(params.learn.observation, model);
  const std::uint64_t cells = static_cast<std::uint64_t>(model.state_count());
  const std::uint64_t states = static_cast<std::uint64_t>(observer.states());
  const std::uint64_t agents = static_cast<std::uint64_t>(params.plan.agents);
  const std::uint64_t runs = static_cast<std::uint64_t>(params.plan.runs);
  // one job: per agent a Q table (8 B), visit counts (4 B), swarm P and V tables (16 B) and
  // with trace_decay > 0 traces (8 B, and 4 B of index) for each of the 4 actions of a state,
  // and a path index (4 B) per cell; the env's and field's arrays
  const std::uint64_t traces = params.learn.trace_decay > 0.0 ? 12 : 0;
  std::uint64_t per_job = agents * (states * kActionCount * (8 + 4 + 16 + traces) + cells * 4) + cells * 20;
  for (const AlgorithmDef* a : algos)  // joint learners: two tables over joint states and actions
    if (is_joint(*a)) per_job = std::max(per_job, joint_table_bytes(observer) * 2);
  const std::uint64_t jobs = algos.size() * runs;
  const int workers = resolve_threads(threads);
  const std::uint64_t in_flight = std::min<std::uint64_t>(jobs, static_cast<std::uint64_t>(workers));
  // a thread on a unit in lanes holds eight runs' state and the tables of every run of the
  // unit until it ends (they are evaluated then)
  std::uint64_t held = per_job;
  for (const AlgorithmDef* a : algos)
    if (in_lanes(model, *a, params, record))
      held = std::max(
          held, kLaneWidth * per_job + lane_unit_runs(params.plan.runs, workers) * agents * states * kActionCount * 8);
  // the logs of every run of every algorithm are held until the end
  const std::uint64_t logs = jobs * static_cast<std::uint64_t>(params.plan.attempts) * (agents + 1) * 4;
  // and the text of curves.csv (and agent_curves.csv): about 64 B a row
  const std::uint64_t text =
      algos.size() * static_cast<std::uint64_t>(params.plan.attempts) * (agents > 1 ? agents + 1 : 1) * 64;
  // recorded fields: 4 B a cell held, about 24 B a cell of CSV text
  std::uint64_t fields = 0;
  if (record.pheromone_every > 0)
    for (const AlgorithmDef* a : algos)
      if (a->pheromone)
        fields += static_cast<std::uint64_t>(params.plan.attempts / record.pheromone_every) * states * 28;
  return in_flight * held + logs + text + fields;
}

const RobotDef& robot_of(const RunInputs& inputs) {
  if (!inputs.robot) throw std::logic_error("the run's inputs hold no robot: the front end must load it");
  return *inputs.robot;
}

const TransitionModel& transitions_of(const RunInputs& inputs) {
  if (!inputs.transitions)
    throw std::logic_error("the run's inputs hold no transition model: the front end must load it");
  return *inputs.transitions;
}

void check_experiment(const WorldDef& world, const std::string& world_source, const ExperimentParams& params,
                      const RunInputs& inputs, int threads, const RecordOptions& record) {
  std::vector<const AlgorithmDef*> algos;
  if (auto e = resolve_algorithms(params.plan.algo, params.plan.agents, algos)) throw InputError("parameters", *e);
  if (world.own_goals() && static_cast<int>(world.agents.size()) != params.plan.agents)
    throw InputError(world_source, "agents",
                     "the world defines " + std::to_string(world.agents.size()) + " agents; run it with --agents " +
                         std::to_string(world.agents.size()) + " (got " + std::to_string(params.plan.agents) + ")");
  if (run_model(world, params.plan).start_cells(params.plan.agents).empty())
    throw InputError(world_source, "agents_block",
                     "no room for " + std::to_string(params.plan.agents) + " agents, one per free cell");
  // the learners of trainers of their own implement epsilon-greedy with a constant alpha only:
  // refuse the rest
  for (const AlgorithmDef* a : algos) {
    if (a->learner == Learner::table) continue;
    if (params.learn.exploration != Exploration::epsilon_greedy)
      throw InputError("parameters", "exploration", std::string(a->name) + " supports epsilon_greedy only");
    if (params.learn.alpha_schedule != AlphaSchedule::constant)
      throw InputError("parameters", "alpha_schedule", std::string(a->name) + " supports a constant alpha only");
    if (params.learn.trace_decay != 0.0)
      throw InputError("parameters", "trace_decay",
                       std::string(a->name) + " learns one step at a time: trace_decay must be 0");
    if (!is_joint(*a)) continue;
    const Observer observer(params.learn.observation, GridModel::build(world));
    if (joint_table_bytes(observer) > kMaxExperimentBytes / 2)
      throw InputError("parameters", "observation",
                       std::string(a->name) + " with observation " + std::string(enum_name(params.learn.observation)) +
                           " needs two tables of " + std::to_string(observer.joint_states()) +
                           " joint states: more than the memory limit of " + std::to_string(kMaxExperimentBytes >> 20) +
                           " MiB");
  }
  if (params.plan.env == EnvKind::physics) {
    check_arena_size(world, world_source, params.plan.agents);
    // a robot too large for its slot is refused (docs/physics.md "Slots")
    check_cell_capacity(world, world_source, robot_of(inputs), inputs.robot_source, params.plan.agents);
  }
  if (params.plan.env == EnvKind::model) {
    transitions_of(inputs);  // read and checked against the world at the door
    if (world.agents_block && params.plan.agents > 1)
      throw InputError(world_source, "agents_block",
                       "a transition model has no blocking agents: run it with shared cells");
  }
  const std::uint64_t bytes = estimated_bytes(world, params, threads, record);
  if (bytes > kMaxExperimentBytes)
    throw InputError("parameters", "runs",
                     "this experiment would need about " + std::to_string((bytes >> 20) + 1) +
                         " MiB, more than the limit of " + std::to_string(kMaxExperimentBytes >> 20) +
                         " MiB (fewer runs, attempts, agents or threads)");
}

ExperimentPlan::ExperimentPlan(const WorldDef& world, const std::string& world_source, const ExperimentParams& params,
                               const RunInputs& inputs, int threads, const RecordOptions& record)
    : world_(world), world_source_(world_source), params_(params), record_(record), inputs_(inputs) {
  check_experiment(world, world_source, params, inputs, threads, record);
  const RunPlan& plan = params.plan;
  resolve_algorithms(plan.algo, plan.agents, algos_);
  model_ = run_model(world, plan);
  // GLPK without thread-local state cannot solve in parallel: Foe-Q runs then on one thread
  for (const AlgorithmDef* a : algos_) serial_ = serial_ || (a->learner == Learner::foe_q && !solver_is_thread_safe());
  // the units: one run each, or the runs of an algorithm that lanes take in lane_unit_runs groups
  const std::size_t runs = static_cast<std::size_t>(plan.runs);
  for (std::size_t a = 0; a < algos_.size(); ++a) {
    const std::size_t group =
        in_lanes(model_, *algos_[a], params, record) ? lane_unit_runs(plan.runs, resolve_threads(threads)) : 1;
    for (std::size_t r = 0; r < runs; r += group) units_.push_back({a * runs + r, std::min(group, runs - r)});
  }
}

void ExperimentPlan::run_unit(std::size_t k, std::span<RunLog> logs) const {
  const Unit& unit = units_[k];
  const std::size_t runs = static_cast<std::size_t>(params_.plan.runs);
  const AlgorithmDef& algo = *algos_[unit.first / runs];
  const int run = static_cast<int>(unit.first % runs);
  RunLog& log = logs[unit.first];
  if (unit.count > 1) return run_in_lanes(model_, algo, params_, run, logs.subspan(unit.first, unit.count), record_);
  switch (params_.plan.env) {
    case EnvKind::physics: log = run_on_physics(world_, model_, robot_of(inputs_), algo, params_, run, record_); break;
    case EnvKind::model: log = run_on_model(model_, transitions_of(inputs_), algo, params_, run, record_); break;
    default: log = run_on_grid(model_, algo, params_, run, record_);
  }
}

// whether the greedy walks have the obstacles moving (docs/semantics.md §4): on the cell model
// (the twin and a transition model evaluate frozen), with moving obstacles, unless asked frozen
bool ExperimentPlan::walks_move() const {
  return model_.has_movers() && params_.plan.evaluation == EvaluationMode::moving && params_.plan.env == EnvKind::grid;
}

// the yardstick of attempts_to_converge (docs/semantics.md §7): the optimum of a policy that
// knows the goal (BFS; over a band, its mean; moving obstacles at their start cells, as the
// curve's walks have them) where the goal is fixed or observed, the search optimum where a band
// moving per attempt is not; none for a goal that moves every step
std::optional<double> ExperimentPlan::reference_length(const ResultsDoc& doc) const {
  if (model_.goal_motion == GoalMotion::per_step) return std::nullopt;
  if (model_.goal_motion == GoalMotion::fixed || model_.own_goals() ||
      params_.learn.observation == Observation::cell_goal)
    return mean_length(doc.optima);  // the curve's walks are frozen
  return doc.search ? std::optional<double>(doc.search->expected) : std::nullopt;
}

Yardstick ExperimentPlan::yardstick() const {
  ResultsDoc doc;
  doc.optima = optimal_makespans(model_, params_.plan.agents);
  doc.search = search_optimum_of(model_, params_.plan.agents);
  return {reference_length(doc), params_.plan.evaluate_every, params_.plan.attempts};
}

ResultsDoc ExperimentPlan::assemble(std::vector<RunLog> logs, int threads, double wall_seconds) const {
  const RunPlan& plan = params_.plan;
  const std::size_t runs = static_cast<std::size_t>(plan.runs);
  ResultsDoc doc;
  doc.world = &world_;
  doc.world_source = world_source_;
  doc.params = &params_;
  // a stop is polled between the stages (and algorithms): the statistics take seconds
  throw_if_stopped(record_.stop);
  doc.optima = optimal_makespans(model_, plan.agents);
  if (model_.has_movers()) doc.free_optima = optimal_makespans(model_, plan.agents, true);
  doc.search = search_optimum_of(model_, plan.agents);
  throw_if_stopped(record_.stop);
  // the optimum of the calibrated model itself: V*(start) by stochastic Q-iteration
  if (plan.env == EnvKind::model)
    doc.model_start_value =
        state_value(stochastic_q_iteration(transitions_of(inputs_), params_.learn.gamma), model_.start);
  // walks among moving obstacles are optimal when they meet the bound with the obstacles' cells free
  std::vector<int> optimal;
  for (const GoalOptimum& o : walks_move() ? doc.free_optima : doc.optima) optimal.push_back(o.length);
  const Yardstick yardstick{reference_length(doc), plan.evaluate_every, plan.attempts};  // as yardstick()
  for (std::size_t a = 0; a < algos_.size(); ++a) {
    throw_if_stopped(record_.stop);
    const std::span<const RunLog> mine(&logs[a * runs], runs);
    AlgorithmResult result{summarize(std::string(algos_[a]->name), mine, optimal, plan.seed, yardstick, record_.stop),
                           makespan_curve(mine),
                           {},
                           evaluation_curve(mine, plan.evaluate_every),
                           std::move(logs[a * runs].pheromone),
                           std::move(logs[a * runs].greedy_paths),
                           in_lanes(model_, *algos_[a], params_, record_)};
    if (plan.agents > 1)
      for (int i = 0; i < plan.agents; ++i) result.agent_curves.push_back(agent_curve(mine, i));
    doc.algorithms.push_back(std::move(result));
  }
  doc.threads = threads;
  doc.wall_seconds = wall_seconds;
  return doc;
}

void check_arena_size(const WorldDef& world, const std::string& world_source, int robots) {
  const std::size_t bodies = physics::arena_bodies(world, robots);
  if (bodies > physics::kMaxArenaBodies)
    throw InputError(world_source, "obstacles",
                     "the robots' arena would hold " + std::to_string(bodies) + " bodies, more than the limit of " +
                         std::to_string(physics::kMaxArenaBodies) +
                         " for the physical twin (fewer obstacles, or the grid alone)");
}

void check_cell_capacity(const WorldDef& world, const std::string& world_source, const RobotDef& robot,
                         const std::string& robot_source, int agents) {
  // every robot that may stand in a cell has a slot there that holds the disc it sweeps when it
  // turns (docs/physics.md "Slots"): all agents on shared cells, one where agents block
  const int capacity = physics::cell_capacity(world.cell_size, robot.footprint_radius());
  const int needed = world.agents_block ? 1 : agents;
  const physics::SlotLattice lattice = physics::slot_lattice(world, agents);
  if (capacity == 0)
    throw InputError(robot_source, "chassis",
                     "the robot (radius " + number_text(robot.footprint_radius()) + " m) does not fit a " +
                         number_text(world.cell_size) + " m cell");
  if (lattice.slot_size() < 2.0 * robot.footprint_radius())
    throw InputError(
        world_source, "cell_size",
        "a " + number_text(world.cell_size) + " m cell holds " + std::to_string(capacity) + " robots of radius " +
            number_text(robot.footprint_radius()) + " m, and " + std::to_string(needed) +
            " may stand in one (shared cells hold every agent): fewer agents, a larger cell_size or agents_block");
}

ResultsDoc run_experiment(const WorldDef& world, const std::string& world_source, const ExperimentParams& params,
                          const RunInputs& inputs, int threads, const RecordOptions& record) {
  const auto t0 = Clock::now();
  const ExperimentPlan plan(world, world_source, params, inputs, threads, record);
  // every unit writes only its own slot
  std::vector<RunLog> logs(plan.slots());
  const int used = plan.max_threads(threads);
  parallel_for(plan.units(), used, [&](std::size_t k) { plan.run_unit(k, logs); });
  return plan.assemble(std::move(logs), used, seconds_since(t0));
}

}  // namespace swarmnav
