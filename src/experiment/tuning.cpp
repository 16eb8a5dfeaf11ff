#include "experiment/tuning.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <optional>

#include "core/stop.hpp"
#include "experiment/parallel.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/json_reader.hpp"
#include "io/output_dir.hpp"
#include "io/results.hpp"
#include "render/palette.hpp"
#include "render/plot.hpp"

namespace swarmnav {

namespace fs = std::filesystem;

std::vector<double> run_objectives(std::span<const RunLog> runs, const Yardstick& yardstick, TuneObjective objective,
                                   double failure_penalty) {
  std::vector<double> values;
  for (const RunLog& r : runs) {
    double base = 0.0, walks = 0.0, failed = 0.0;
    if (objective == TuneObjective::evaluation_area) {
      for (double v : r.evaluation) base += v;
      if (!r.evaluation.empty()) base /= static_cast<double>(r.evaluation.size()) * yardstick.length.value_or(1.0);
    } else {
      base = run_converged_at(r, *yardstick.length, yardstick.every).value_or(yardstick.attempts + 1) /
             static_cast<double>(yardstick.attempts);
    }
    for (std::size_t g = 0; g < r.greedy.size(); ++g) walks += 1.0, failed += greedy_walk_arrived(r, g) ? 0.0 : 1.0;
    values.push_back(base + failure_penalty * (walks > 0.0 ? failed / walks : 0.0));
  }
  return values;
}

namespace {
double mean_of(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

// the mean and its standard error (the sample deviation over sqrt(n); 0 for one value)
std::vector<double> mean_and_error(const std::vector<double>& values) {
  const double mean = mean_of(values), n = static_cast<double>(values.size());
  double squares = 0.0;
  for (double v : values) squares += (v - mean) * (v - mean);
  return {mean, values.size() > 1 ? std::sqrt(squares / (n - 1.0) / n) : 0.0};
}
}  // namespace

double tuning_objective(std::span<const RunLog> runs, const Yardstick& yardstick, TuneObjective objective,
                        double failure_penalty) {
  return mean_of(run_objectives(runs, yardstick, objective, failure_penalty));
}

namespace {

// the learner's runs on one world, one after another on the calling thread
std::vector<double> objectives_on(const TuneSpec& spec, std::size_t w, const ExperimentParams& params,
                                  const TuneOptions& options) {
  const RecordOptions record{0, options.stop, options.lanes};
  const ExperimentPlan plan(spec.worlds[w], spec.world_files[w], params, RunInputs{}, 1, record);
  std::vector<RunLog> logs(plan.slots());
  for (std::size_t k = 0; k < plan.units(); ++k) plan.run_unit(k, logs);
  return run_objectives(logs, plan.yardstick(), spec.objective, spec.failure_penalty);
}

Spread thread_pool(int threads) {
  return [threads](std::size_t count, std::size_t width, const std::function<std::vector<double>(std::size_t)>& job) {
    std::vector<double> values(count * width);
    parallel_for(count, threads, [&](std::size_t k) {
      const std::vector<double> mine = job(k);
      std::copy(mine.begin(), mine.end(), values.begin() + static_cast<std::ptrdiff_t>(k * width));
    });
    return values;
  };
}

// DIR claimed for a tuning: the spec recorded in DIR/tune-spec.json, another refused
std::unique_ptr<OutputDir> claim_tuning(const TuneSpec& spec, const std::string& dir, const std::string& flag) {
  auto out = std::make_unique<OutputDir>(dir, flag, OutputKind::tune,
                                         std::vector<std::string>{"tune-spec.json", "tune.json", "tune.png"},
                                         "tune-spec.json");
  const std::string record = out->file("tune-spec.json");
  if (fs::exists(record)) {
    if (json_read::read_text(record) != spec.canonical)
      throw InputError(flag, "",
                       dir +
                           " holds a different tuning (its tune-spec.json differs from this spec): use another "
                           "--out, or remove it to start over");
  } else {
    write_file_atomic(record, spec.canonical);
  }
  out->keep();  // what a tuning has written is its resume, whatever happens next
  return out;
}

// every world's plan checked (the parameters at each end of every range too), so that a spec the
// worlds refuse writes nothing
void check_tuning(const TuneSpec& spec) {
  for (std::size_t w = 0; w < spec.worlds.size(); ++w) {
    const ExperimentParams& p = spec.parameters.params;
    const ExperimentPlan plan(spec.worlds[w], spec.world_files[w], p, RunInputs{}, 1);
    if (spec.objective == TuneObjective::attempts_to_converge && !plan.yardstick().length)
      throw InputError(spec.source, "objective",
                       spec.world_files[w] + " has no reference optimum to converge to: use evaluation_area");
    for (const double u : {0.0, 1.0}) {
      const std::vector<double> end =
          tune::values_at(spec.tuning.space, std::vector<double>(spec.tuning.space.size(), u));
      const ExperimentParams at = params_at(spec, end);
      ExperimentPlan(spec.worlds[w], spec.world_files[w], at, RunInputs{}, 1);
    }
  }
}

// the progress of a tuning, reported after every evaluation
struct Progress {
  Progress(const TuneOptions& o, int all) : options(o), total(all) {}
  const TuneOptions& options;
  int total = 0;
  std::atomic<int> done{0};
  int skipped = 0;
  std::mutex mutex;

  void finished(const std::string& what) {
    const int now = ++done;
    if (!options.progress) return;
    const std::lock_guard lock(mutex);
    options.progress({now, total, skipped, what});
  }
};

// the batch evaluator of run_tuning: the journal's values, the rest computed and recorded
tune::BatchEvaluator batch_evaluator(const TuneSpec& spec, const TuneOptions& options, const Spread& spread,
                                     const TuneJournal& journal, Progress& progress) {
  return [&](std::span<const tune::Evaluation> batch) {
    std::vector<std::optional<double>> known;
    std::vector<std::size_t> todo;
    for (const tune::Evaluation& e : batch) {
      known.push_back(journal.recorded(e));
      if (!known.back()) todo.push_back(known.size() - 1);
    }
    progress.skipped += static_cast<int>(batch.size() - todo.size());
    progress.done += static_cast<int>(batch.size() - todo.size());
    const int before = progress.done;
    const std::vector<double> computed = spread(todo.size(), 1, [&](std::size_t k) {
      const tune::Evaluation& e = batch[todo[k]];
      const double value = evaluate_params(spec, params_at(spec, e.values), options);
      journal.record(e, value);
      progress.finished(std::string(tune::method_name(e.method)) + " " + std::to_string(e.index));
      return std::vector<double>{value};
    });
    progress.done = before + static_cast<int>(todo.size());  // those of other processes too
    // what another process computed, recorded by the one that writes
    for (std::size_t k = 0; k < todo.size(); ++k) journal.record_if_missing(batch[todo[k]], computed[k]);
    std::vector<double> values;
    for (std::size_t k = 0, next = 0; k < batch.size(); ++k) values.push_back(known[k] ? *known[k] : computed[next++]);
    return values;
  };
}

// every optimiser's best and the defaults, on the tuning's seeds and on the re-scoring ones
void rescore(const TuneSpec& spec, const TuneOptions& options, const Spread& spread, TuneOutcome& outcome) {
  std::vector<std::vector<double>> points;
  std::vector<double> tuned;
  for (tune::Method m : spec.tuning.methods) {
    const tune::Evaluation* best = tune::best_of(outcome.results.trace, m);
    points.push_back(best->values);
    tuned.push_back(best->objective);
  }
  points.push_back(default_values(spec));
  // every point on the new seeds (its mean and the standard error of the mean over runs), and
  // the defaults on the tuning's own
  const std::size_t n = points.size();
  const std::vector<double> values = spread(n + 1, 2, [&](std::size_t k) {
    ExperimentParams p = params_at(spec, points[std::min(k, n - 1)]);
    if (k < n) p.plan.seed = spec.rescore_seed, p.plan.runs = spec.rescore_runs;
    return mean_and_error(run_objectives_at(spec, p, options));
  });
  const auto rescored = [&](std::size_t k, double tuned_value) {
    return TuneRescore{tuned_value, values[2 * k], values[2 * k + 1]};
  };
  for (std::size_t k = 0; k + 1 < n; ++k) outcome.results.best.push_back(rescored(k, tuned[k]));
  outcome.results.defaults = rescored(n - 1, values[2 * n]);
}

std::vector<std::uint8_t> tune_plot(const TuneSpec& spec, const TuneOutcome& outcome) {
  render::PlotDef def;
  def.title = spec.name + ": the best objective by evaluation";
  def.x_label = "evaluation";
  def.y_label = std::string(objective_name(spec.objective)) + " (lower is better)";
  int colour = 0;
  for (tune::Method m : spec.tuning.methods) {
    render::PlotSeries s{std::string(tune::method_name(m)), {}, tune::best_so_far(outcome.results.trace, m), {}, {},
                         render::palette::agent(colour++)};
    for (std::size_t k = 0; k < s.mean.size(); ++k) s.x.push_back(static_cast<double>(k + 1));
    def.series.push_back(std::move(s));
  }
  return render::encode_png(render::plot_curves(def));
}

}  // namespace

std::vector<double> run_objectives_at(const TuneSpec& spec, const ExperimentParams& params,
                                      const TuneOptions& options) {
  std::vector<double> sum(static_cast<std::size_t>(params.plan.runs), 0.0);
  for (std::size_t w = 0; w < spec.worlds.size(); ++w) {
    const std::vector<double> on = objectives_on(spec, w, params, options);
    for (std::size_t r = 0; r < sum.size(); ++r) sum[r] += on[r];
  }
  for (double& v : sum) v /= static_cast<double>(spec.worlds.size());
  return sum;
}

double evaluate_params(const TuneSpec& spec, const ExperimentParams& params, const TuneOptions& options) {
  return mean_of(run_objectives_at(spec, params, options));
}

TuneOutcome run_tune(const TuneSpec& spec, const std::string& dir, const std::string& dir_flag,
                     const TuneOptions& options) {
  check_tuning(spec);
  std::unique_ptr<OutputDir> claim;
  std::optional<InputError> refused;
  try {
    if (options.write) claim = claim_tuning(spec, dir, dir_flag);
  } catch (const InputError& e) {
    if (!options.agree) throw;
    refused = e;
  }
  if (options.agree && !options.agree(!refused)) {
    if (refused) throw *refused;
    throw InputError(dir_flag, "", dir + " was refused by the process that writes it");
  }
  const Spread spread = options.spread ? options.spread : thread_pool(options.threads);
  const TuneJournal journal(dir, options.write);
  Progress progress(options, spec.tuning.budget * static_cast<int>(spec.tuning.methods.size()));
  TuneOutcome outcome;
  try {
    outcome.results.trace = tune::run_tuning(spec.tuning, batch_evaluator(spec, options, spread, journal, progress));
    rescore(spec, options, spread, outcome);
  } catch (const Interrupted&) {
    outcome.stopped = true;
  }
  // what ran and what an earlier start had finished: the progress counted both
  outcome.skipped = progress.skipped;
  outcome.ran = progress.done - progress.skipped;
  if (outcome.stopped) return outcome;
  if (options.write)
    write_files_atomic({{claim->file("tune.png"),
                         [&] {
                           const std::vector<std::uint8_t> png = tune_plot(spec, outcome);
                           return std::string(png.begin(), png.end());
                         }()},
                        {claim->file("tune.json"), tune_json(spec, outcome.results)}});
  return outcome;
}

}  // namespace swarmnav
