#include "experiment/validation.hpp"

#include <array>
#include <cmath>
#include <mutex>
#include <optional>
#include <span>
#include <type_traits>

#include "core/grid_env.hpp"
#include "core/grid_model.hpp"
#include "core/model_env.hpp"
#include "experiment/experiment.hpp"
#include "experiment/parallel.hpp"
#include "io/input_error.hpp"
#include "learn/evaluate.hpp"
#include "learn/trainer.hpp"
#include "physics/physics_env.hpp"

namespace swarmnav {

struct DriveCache::Drive {
  GreedyWalk robots;
  physics::PhysicsStats stats;
  double sim_seconds = 0.0;
  std::vector<physics::TracePoint> trace;
  std::vector<physics::ScanRecord> scans;
  // every decision of the drive: agent, the state it read, the action it took, in order
  std::vector<std::array<int, 3>> decisions;
};

DriveCache::DriveCache() = default;
DriveCache::~DriveCache() = default;

namespace {
// whether `tables` make every decision of a drive
bool repeats(std::span<const QTable> tables, const DriveCache::Drive& drive) {
  for (const auto& [agent, state, action] : drive.decisions)
    if (static_cast<int>(greedy_action(tables[agent].row(state))) != action) return false;
  return true;
}
}  // namespace

std::shared_ptr<const DriveCache::Drive> DriveCache::find(std::span<const QTable> tables) const {
  const std::lock_guard<std::mutex> hold(lock_);
  for (const auto& drive : drives_)
    if (repeats(tables, *drive)) return drive;
  return nullptr;
}

void DriveCache::add(std::shared_ptr<const Drive> drive) {
  const std::lock_guard<std::mutex> hold(lock_);
  drives_.push_back(std::move(drive));
}

namespace {
struct Rollout {
  GreedyWalk grid;
  std::shared_ptr<const DriveCache::Drive> drive;  // its own, or the earlier one it repeats
  bool drove = false;
};

// TablePolicy, writing down each decision it makes
struct RecordingPolicy {
  static constexpr bool independent_tables = TablePolicy::independent_tables;
  TablePolicy policy;
  std::vector<std::array<int, 3>>* decisions;
  template <class Env>
  void operator()(const Env& env, std::span<Action> actions) const {
    policy(env, actions);
    for (int i = 0; i < env.agent_count(); ++i)
      if (env.searching(i)) decisions->push_back({i, policy.memory.read[i], static_cast<int>(actions[i])});
  }
  int walk_states(int cells) const { return policy.walk_states(cells); }
};

// robots that draw nothing: every noise that draws is off
bool noise_free(const RobotNoise& n) {
  return n.wheel_noise == 0.0 && n.wheel_slip == 0.0 && n.wheel_radius_error == 0.0 && n.track_error == 0.0 &&
         n.gyro_noise == 0.0 && n.gyro_bias == 0.0;
}
}  // namespace

void check_validation(const WorldDef& world, const std::string& world_source, const ExperimentParams& params,
                      const RunInputs& inputs, int rollouts, int threads) {
  std::vector<const AlgorithmDef*> algos;
  if (auto e = resolve_algorithms(params.plan.algo, params.plan.agents, algos)) throw InputError("parameters", *e);
  if (algos.size() != 1 || algos[0]->learner != Learner::table)
    throw InputError("--algo", "algo",
                     "validate takes one table learner (not all, ffq, foe-q, minimax-q, nash-q or wolf-phc)");
  ExperimentParams physical = params;
  physical.plan.env = EnvKind::physics;
  physical.plan.runs = rollouts;
  check_experiment(world, world_source, physical, inputs, threads, {});
  // training on a calibrated model: its file is checked as `run --env model` checks it
  if (params.plan.env == EnvKind::model) {
    ExperimentParams trained = params;
    trained.plan.runs = rollouts;
    check_experiment(world, world_source, trained, inputs, threads, {});
  }
}

std::string trained_on(EnvKind env) {
  switch (env) {
    case EnvKind::grid: return "the cell model";
    case EnvKind::model: return "the calibrated transition model";
    case EnvKind::physics: return "the robots";
  }
  return "";
}

namespace {
// what every rollout shares: the world, its model, the robot, what they train on, and the drives
struct RolloutSetup {
  const WorldDef& world;
  const GridModel& model;
  const RobotDef& robot;
  const TransitionModel* transitions;  // env model only
  const AlgorithmDef& algo;
  const ExperimentParams& params;
  const StopFlag* stop;
  bool reuse;  // drives may be taken from `cache` (robots without noise, no scans kept)
  DriveCache& cache;
  bool record_scans;
};

// each rollout k ⇒ its policy trained on plan.env (run k's seed), driven by the robots, unless it
// makes every decision of a drive already done (converged policies often agree along their
// path), on `threads` threads
std::vector<Rollout> train_and_drive(const RolloutSetup& set, int rollouts, int threads) {
  const GridModel& model = set.model;
  const RunPlan& plan = set.params.plan;
  std::vector<Rollout> results(static_cast<std::size_t>(rollouts));
  parallel_for(results.size(), threads, [&](std::size_t k) {
    const auto run = static_cast<std::uint64_t>(k);
    Rollout& r = results[k];
    // the drive of a trained policy: its greedy walk on the robots, or an earlier one it repeats
    // (`grid` gives the cell model's makespan of the same policy)
    const auto drive_policy = [&](const auto& trainer, GridEnv& grid) {
      r.grid = greedy_makespan(grid, trainer.tables(), model.goal_cells.front(), plan.max_steps, trainer.observer());
      if (set.reuse && (r.drive = set.cache.find(trainer.tables()))) return;
      physics::PhysicsEnv env(set.world, model, set.robot, plan.agents, plan.seed, run, {}, plan.noise);
      env.record_trace(true);
      env.record_scans(set.record_scans);
      env.set_stop(set.stop);
      auto drive = std::make_shared<DriveCache::Drive>();
      drive->robots =
          greedy_walk(env, RecordingPolicy{TablePolicy{trainer.tables(), trainer.observer()}, &drive->decisions},
                      model.goal_cells.front(), plan.max_steps);
      drive->stats = env.stats();
      drive->sim_seconds = env.sim_time();
      drive->trace = env.trace();
      drive->scans = env.scans();
      r.drive = drive;
      r.drove = true;
      if (set.reuse) set.cache.add(std::move(drive));
    };
    // training on the environment the plan names
    GridEnv grid(model, plan.agents, plan.seed, run);
    const auto train_on = [&](auto& env) {
      Trainer<std::remove_reference_t<decltype(env)>> trainer(set.algo, set.params.learn, plan.agents, model, plan.seed,
                                                              run);
      RunLog log;
      trainer.train(env, plan.attempts, plan.max_steps, log, 0, set.stop);
      drive_policy(trainer, grid);
    };
    switch (plan.env) {
      case EnvKind::grid: train_on(grid); break;
      case EnvKind::model: {
        ModelEnv env(model, *set.transitions, plan.agents, plan.seed, run);
        train_on(env);
        break;
      }
      case EnvKind::physics: {
        physics::PhysicsEnv env(set.world, model, set.robot, plan.agents, plan.seed, run, {}, plan.noise);
        env.set_stop(set.stop);
        train_on(env);
        break;
      }
    }
  });
  return results;
}

// the rollouts ⇒ the report, gathered in rollout order: the same bytes whatever the thread count
ValidationReport gather_report(std::span<const Rollout> results, const AlgorithmDef& algo, const RobotDef& robot) {
  const int rollouts = static_cast<int>(results.size());
  ValidationReport report;
  report.algorithm = std::string(algo.name);
  report.rollouts = rollouts;
  double steps = 0.0, grid_steps = 0.0, position = 0.0, heading = 0.0, joint_seconds = 0.0, belief = 0.0;
  std::int64_t joint_steps = 0, belief_samples = 0;
  for (std::size_t k = 0; k < results.size(); ++k) {
    const DriveCache::Drive& r = *results[k].drive;
    report.drives += results[k].drove;
    // a success is an arrival on the goal itself, not one a drifting localization believes in
    const bool false_arrival = r.stats.false_arrivals > 0;
    report.successes += r.robots.arrived && !false_arrival;
    report.false_arrivals += r.robots.arrived && false_arrival;
    report.misread_cells += r.stats.misread_cells;
    steps += r.robots.length;
    grid_steps += results[k].grid.length;
    report.primitives += r.stats.primitives;
    report.collisions += r.stats.collisions;
    report.robot_contact_steps += r.stats.robot_contacts;
    report.timeouts += r.stats.timeouts;
    report.robot_contact_events += r.stats.robot_contact_events;
    report.robot_contact_seconds += r.stats.robot_contact_seconds;
    report.glide_contacts += r.stats.glide_contacts;
    report.held += r.stats.held;
    joint_steps += r.stats.joint_steps;
    joint_seconds += r.stats.joint_step_seconds_sum;
    report.joint_step_seconds_max = std::max(report.joint_step_seconds_max, r.stats.joint_step_seconds_max);
    report.agreements += r.stats.agreements;
    position += r.stats.position_error_sum;
    heading += r.stats.heading_error_sum;
    report.position_error_max = std::max(report.position_error_max, r.stats.position_error_max);
    report.heading_error_max = std::max(report.heading_error_max, r.stats.heading_error_max * 180.0 / M_PI);
    report.sim_seconds += r.sim_seconds;
    belief += r.stats.belief_error_sum;
    belief_samples += r.stats.belief_samples;
    report.belief_error_max = std::max(report.belief_error_max, r.stats.belief_error_max);
    report.scans += r.stats.scans;
    report.scan_fixes += r.stats.scan_fixes;
    for (const physics::ScanRecord& s : r.scans) {
      const physics::Pose at = s.scan.pose, sensor = physics::sensor_origin(robot.lidar, at);
      report.scan_trace.push_back({static_cast<int>(k), s.agent, s.scan.time, at.x, at.y, at.heading, s.believed.x,
                                   s.believed.y, s.believed.heading, sensor.x, sensor.y, s.scan.ranges});
    }
    for (const physics::TracePoint& t : r.trace)
      report.poses.push_back({static_cast<int>(k), t.agent, t.step, t.time, t.pose.x, t.pose.y, t.pose.heading,
                              t.believed.x, t.believed.y, t.believed.heading});
  }
  report.steps_mean = steps / rollouts;
  if (joint_steps > 0) report.joint_step_seconds_mean = joint_seconds / static_cast<double>(joint_steps);
  report.grid_steps_mean = grid_steps / rollouts;
  if (belief_samples > 0) report.belief_error_mean = belief / static_cast<double>(belief_samples);
  if (report.primitives > 0) {
    report.position_error_mean = position / static_cast<double>(report.primitives);
    report.heading_error_mean = heading / static_cast<double>(report.primitives) * 180.0 / M_PI;
  }
  return report;
}
}  // namespace

ValidationReport validate_on_robots(const WorldDef& world, const std::string& world_source,
                                    const ExperimentParams& params, const RunInputs& inputs, int rollouts, int threads,
                                    const StopFlag* stop, bool reuse_drives, DriveCache* drives, bool record_scans) {
  check_validation(world, world_source, params, inputs, rollouts, threads);
  std::vector<const AlgorithmDef*> algos;
  resolve_algorithms(params.plan.algo, params.plan.agents, algos);
  const GridModel model = run_model(world, params.plan);
  const RobotDef& robot = robot_of(inputs);
  const AlgorithmDef& algo = *algos[0];
  DriveCache own;
  const RolloutSetup set{world,
                         model,
                         robot,
                         params.plan.env == EnvKind::model ? &transitions_of(inputs) : nullptr,
                         algo,
                         params,
                         stop,
                         reuse_drives && noise_free(params.plan.noise) && !record_scans,
                         drives ? *drives : own,
                         record_scans};
  const std::vector<Rollout> results = train_and_drive(set, rollouts, threads);
  return gather_report(results, algo, robot);
}

}  // namespace swarmnav
