// tuning a learner's parameters (docs/tuning.md): the optimisers of tune/ asked for points,
// each point scored by training the learner on every world of the spec, evaluations spread
// over threads (or ranks), each recorded in DIR/evaluations/ as it finishes, so that a tuning
// killed at any moment and started again redoes none and ends with the same tune.json as one
// that ran through; then every optimiser's best point, and the defaults, re-scored on seeds the
// tuning never used
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/stop.hpp"
#include "experiment/experiment.hpp"
#include "experiment/sweep.hpp"
#include "io/tune_json.hpp"
#include "learn/run_log.hpp"
#include "tune/tuning.hpp"

namespace swarmnav {

// the objective of each of one learner's runs, lower being better (docs/tuning.md
// "Objectives"): evaluation_area, the mean over the run's evaluations of the greedy makespan (the
// cap where a walk does not arrive) over the yardstick's length; attempts_to_converge, the attempt
// at which the run converged (attempts + 1 where it never did) over the attempts; each plus
// failure_penalty times the share of the run's greedy walks after training that do not arrive
std::vector<double> run_objectives(std::span<const RunLog> runs, const Yardstick& yardstick, TuneObjective objective,
                                   double failure_penalty);
// their mean: the objective of the runs
double tuning_objective(std::span<const RunLog> runs, const Yardstick& yardstick, TuneObjective objective,
                        double failure_penalty);

// spreads `count` computations of `width` values each over the workers and returns them in
// order, job k's at [k * width, (k + 1) * width) (the thread pool's by default; the MPI build's
// over ranks)
using Spread = std::function<std::vector<double>(std::size_t count, std::size_t width,
                                                 const std::function<std::vector<double>(std::size_t)>& job)>;

struct TuneOptions {
  int threads = 0;  // 0: every core
  LaneOptions lanes{};
  const StopFlag* stop = nullptr;                      // set: running evaluations are abandoned
  std::function<void(const SweepProgress&)> progress;  // after every evaluation, from a worker
  Spread spread;                                       // empty: `threads` threads
  bool write = true;                                   // false: another rank writes (MPI)
  // with several processes: told whether this one claimed DIR (or had nothing to claim),
  // returns whether all did, so that a refusal on the writer stops every process
  std::function<bool(bool)> agree;
};

struct TuneOutcome {
  TuneResults results;
  int ran = 0, skipped = 0;  // evaluations computed now, and read back from an earlier start
  bool stopped = false;
};

// the objective of each run of the learner at `params`, the mean over the spec's worlds of run
// r's (InputError where a world refuses the parameters), and their mean
std::vector<double> run_objectives_at(const TuneSpec& spec, const ExperimentParams& params, const TuneOptions& options);
double evaluate_params(const TuneSpec& spec, const ExperimentParams& params, const TuneOptions& options);

// claims DIR (refusing one that holds another tuning, InputError naming `dir_flag`), runs the
// tuning, writes DIR/tune.json and DIR/tune.png
TuneOutcome run_tune(const TuneSpec& spec, const std::string& dir, const std::string& dir_flag,
                     const TuneOptions& options);

}  // namespace swarmnav
