// one experiment: every chosen algorithm trained for `runs` independent runs on one world,
// the runs spread over threads; the results do not depend on the thread count
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/grid_model.hpp"
#include "core/robot_def.hpp"
#include "core/run_inputs.hpp"
#include "core/stop.hpp"
#include "core/transition_model.hpp"
#include "core/world_def.hpp"
#include "experiment/parallel.hpp"
#include "io/results.hpp"
#include "learn/algorithm.hpp"
#include "learn/evaluate.hpp"
#include "learn/lane_trainer.hpp"
#include "learn/params.hpp"
#include "learn/run_log.hpp"

namespace swarmnav {

// whether cell-model runs LaneTrainer takes run eight at a time in SIMD lanes, and on which
// instruction set: the same bytes every way (docs/algorithms.md "Eight runs in SIMD lanes").
// At `best`, only where they pay off (lanes_pay_off); a target named, always
struct LaneOptions {
  bool on = true;
  SimdTarget target = SimdTarget::best;
};

// what to record beyond the curves, and when to give up (results do not depend on either)
struct RecordOptions {
  int pheromone_every = 0;         // Phe-* algorithms: run 0's field after every k-th attempt (0: never)
  const StopFlag* stop = nullptr;  // set: the runs unwind with Interrupted (between attempts, or
                                   // between primitives on the robots)
  LaneOptions lanes{};
};

// the cell model a run plays on: the world's, with the run's start setting (start_spread)
GridModel run_model(const WorldDef& world, const RunPlan& plan);
// how a run's greedy walks go (the evaluation parameters)
EvaluationPlan evaluation_plan(const RunPlan& plan);

// one run of one algorithm on the cell model: training, then the greedy evaluation
RunLog run_on_grid(const GridModel& model, const AlgorithmDef& algo, const ExperimentParams& params, int run,
                   const RecordOptions& record = {});
// the same with robots in Bullet executing every action (docs/physics.md "Training on the robots")
RunLog run_on_physics(const WorldDef& world, const GridModel& model, const RobotDef& robot, const AlgorithmDef& algo,
                      const ExperimentParams& params, int run, const RecordOptions& record = {});

// the same on a calibrated transition model (ModelEnv: outcomes drawn from P(s'|s,a))
RunLog run_on_model(const GridModel& model, const TransitionModel& transitions, const AlgorithmDef& algo,
                    const ExperimentParams& params, int run, const RecordOptions& record = {});

inline constexpr std::uint64_t kMaxExperimentBytes = 8ULL << 30;

// the memory an experiment needs at most: the tables of the runs in flight, every log, the text
std::uint64_t estimated_bytes(const WorldDef& world, const ExperimentParams& params, int threads,
                              const RecordOptions& record);

// the robot and the transition model of the run's inputs; std::logic_error when the door did not
// load what the plan runs on (a bug of the front end, not bad input)
const RobotDef& robot_of(const RunInputs& inputs);
const TransitionModel& transitions_of(const RunInputs& inputs);

// what only the world, the parameters and the run's inputs together can refuse (an unknown
// algorithm, a world without room for the agents, a robot too large for its slot, a transition
// model for a world with blocking agents, more memory than kMaxExperimentBytes); throws
// InputError naming `world_source`, the robot file or the parameter
void check_experiment(const WorldDef& world, const std::string& world_source, const ExperimentParams& params,
                      const RunInputs& inputs, int threads, const RecordOptions& record);

// an experiment cut into units, one run of one algorithm each (or a few, in lanes), so that
// one pool can interleave the units of many experiments (a sweep); the world and the
// parameters are the caller's and must outlive the plan and the ResultsDoc it assembles
// (which points at them); the plan keeps its own copy of the inputs
class ExperimentPlan {
 public:
  // check_experiment first (InputError); `threads` only sizes the memory check
  ExperimentPlan(const WorldDef& world, const std::string& world_source, const ExperimentParams& params,
                 const RunInputs& inputs, int threads, const RecordOptions& record = {});

  // the logs of all units: run r of algorithm a in slot a * runs + r
  std::size_t slots() const { return algos_.size() * static_cast<std::size_t>(params_.plan.runs); }
  std::size_t units() const { return units_.size(); }
  // unit k: one run, or several runs of one algorithm trained side by side in lanes; it
  // writes its runs' slots of `logs` (size slots()) only; any thread, any order
  void run_unit(std::size_t k, std::span<RunLog> logs) const;
  // at most this many threads may run units at once: Foe-Q's GLPK may not solve in parallel
  int max_threads(int threads) const { return serial_ ? 1 : resolve_threads(threads); }
  // what attempts_to_converge measures the plan's runs against (docs/semantics.md §7)
  Yardstick yardstick() const;
  // the ResultsDoc of every unit's log, in unit order
  ResultsDoc assemble(std::vector<RunLog> logs, int threads, double wall_seconds) const;

 private:
  std::optional<double> reference_length(const ResultsDoc& doc) const;
  bool walks_move() const;
  const WorldDef& world_;
  std::string world_source_;
  const ExperimentParams& params_;
  RecordOptions record_;
  std::vector<const AlgorithmDef*> algos_;
  GridModel model_;
  RunInputs inputs_;  // the plan's own copy
  bool serial_ = false;
  struct Unit {
    std::size_t first = 0, count = 1;  // its slots
  };
  std::vector<Unit> units_;
};

// InputError naming `world_source` when the robots' arena of `world` would hold more bodies
// than the physical twin takes (physics::kMaxArenaBodies)
void check_arena_size(const WorldDef& world, const std::string& world_source, int robots);
// InputError unless a cell holds every robot that may stand in it (the robot file's chassis
// when not even one fits, else the world's cell_size, naming the capacity)
void check_cell_capacity(const WorldDef& world, const std::string& world_source, const RobotDef& robot,
                         const std::string& robot_source, int agents);

// the whole experiment: every unit of its plan on `threads` threads, then assembled
ResultsDoc run_experiment(const WorldDef& world, const std::string& world_source, const ExperimentParams& params,
                          const RunInputs& inputs, int threads, const RecordOptions& record = {});

}  // namespace swarmnav
