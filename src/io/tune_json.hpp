// tuning specs (docs/tuning.md "The tuning spec"): what `swarmnav tune` searches. A JSON object:
//   "name":        the tuning's name (the default output folder, results/<name>)
//   "algorithm":   the learner tuned, e.g. "sarsa"
//   "agents":      its agent count (default 1)
//   "worlds":      world files, relative to the spec file; the objective is their mean
//   "parameters":  the other parameters of every evaluation (the names of a run's --spec)
//   "search":      {"name": {"min": a, "max": b, "scale": "linear" | "log"}, ...}: the numeric
//                  learning parameters searched (integers rounded)
//   "objective":   "evaluation_area" (default) | "attempts_to_converge"
//   "failure_penalty": added times the share of greedy walks that fail after training (default 1)
//   "budget":      evaluations per optimiser (default 60)
//   "optimizers":  any of "ga", "firefly", "random" (default all three)
//   "population":  GA and Firefly's population, random search's batch (default 10)
//   "seed":        the optimisers' seed (default 1); the runs' seed is the parameters' "seed"
//   "rescore":     {"seed": s, "runs": n}: every optimiser's best point, and the defaults, run
//                  again on seeds the tuning never used (default: seed + 1000003, the same runs)
// Errors name the file and the field; the worlds are read when the spec is.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/world_def.hpp"
#include "io/spec_json.hpp"
#include "tune/tuning.hpp"

namespace swarmnav {

enum class TuneObjective { evaluation_area, attempts_to_converge };

struct TuneSpec {
  std::string source;
  std::string name;
  std::vector<std::string> world_files;  // as the spec names them
  std::vector<WorldDef> worlds;
  ParamSet parameters;  // algorithm and agents included
  tune::TuningDef tuning;
  TuneObjective objective = TuneObjective::evaluation_area;
  double failure_penalty = 1.0;
  std::uint64_t rescore_seed = 0;
  int rescore_runs = 0;
  std::string canonical;  // the spec as a tuning folder records it: a changed spec differs
};

// the spec's own values of the searched parameters (the defaults a tuning is compared with)
std::vector<double> default_values(const TuneSpec& spec);

// the parameters of an evaluation: the spec's, with the searched ones at `values` (in the
// order of tuning.space)
ExperimentParams params_at(const TuneSpec& spec, const std::vector<double>& values);

std::string_view objective_name(TuneObjective objective);

// a point's objective on the tuning's seeds and on the re-scoring ones
struct TuneRescore {
  double tuned = 0.0;
  double rescored = 0.0;
  double rescored_se = 0.0;  // the standard error of the re-score's mean over its runs
};

// the re-score's 95 % interval of the mean over runs (mean +- 1.96 standard errors)
std::array<double, 2> rescored_interval(const TuneRescore& r);

// what a tuning found: every evaluation, each optimiser's best point (in the spec's order of
// optimisers) and the defaults, re-scored
struct TuneResults {
  tune::TuningTrace trace;
  std::vector<TuneRescore> best;
  TuneRescore defaults;
};

// tune.json (docs/tuning.md "Outputs and resuming"): the spec, every evaluation, each optimiser's best
// with its curve of the best by evaluation, the defaults
std::string tune_json(const TuneSpec& spec, const TuneResults& results);

// DIR/evaluations/<optimiser>-<index>.json: one finished evaluation, read back on a restart
class TuneJournal {
 public:
  // write = false: only read (another process writes)
  TuneJournal(const std::string& dir, bool write);
  // the recorded objective of `e`, if an earlier start finished it (InputError naming the file
  // when it records another point: the folder was not made by this spec)
  std::optional<double> recorded(const tune::Evaluation& e) const;
  void record(const tune::Evaluation& e, double objective) const;
  void record_if_missing(const tune::Evaluation& e, double objective) const;

 private:
  std::string path(const tune::Evaluation& e) const;
  std::string dir_;
  bool write_;
};

TuneSpec parse_tune(std::string_view text, const std::string& source, const std::string& base_dir);
TuneSpec load_tune(const std::string& path);

}  // namespace swarmnav
