// swarmnav tune: a learner's parameters tuned by the Genetic and Firefly algorithms against
// random search (docs/tuning.md), resumable, with a progress bar
#include <array>
#include <chrono>
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/lane_option.hpp"
#include "cli/sweep_progress.hpp"
#include "experiment/parallel.hpp"
#include "experiment/tuning.hpp"
#include "io/input_error.hpp"
#ifdef SWARMNAV_WITH_MPI
#include "mpi/mpi_tune.hpp"
#endif

namespace swarmnav::cli {

namespace {
struct TuneCliOptions {
  std::string spec, out, simd;
  int threads = 0;
  bool quiet = false;
};

// four significant digits: the objective of a few runs carries no more; the re-score with its
// 95 % interval over runs
void print_row(const std::string& name, const TuneRescore& r) {
  const std::array<double, 2> interval = rescored_interval(r);
  std::printf("  %-8s %10.4g %10.4g  [%.4g, %.4g]\n", name.c_str(), r.tuned, r.rescored, interval[0], interval[1]);
}

void print_outcome(const TuneSpec& spec, const TuneOutcome& r, const std::string& dir, double seconds, int threads) {
  std::printf("%s: %zu evaluations (%d now, %d finished before) in %s on %d threads\n", spec.name.c_str(),
              r.results.trace.evaluations.size(), r.ran, r.skipped, clock_text(seconds).c_str(), threads);
  std::printf("  %-8s %10s %10s %s\n", "", "objective", "rescored", "[95 % interval]");
  for (std::size_t k = 0; k < spec.tuning.methods.size(); ++k)
    print_row(std::string(tune::method_name(spec.tuning.methods[k])), r.results.best[k]);
  print_row("defaults", r.results.defaults);
  std::printf("results: %s/tune.json, %s/tune.png\n", dir.c_str(), dir.c_str());
}

// `lead`: the process that writes and prints (the only one without MPI)
int tune_here(const TuneCliOptions& o, const SignalStop& stop, TuneOptions options, bool lead) {
  const TuneSpec spec = load_tune(o.spec);
  const std::string dir = output_path(o.out, "results/" + spec.name);
  auto bar = std::make_shared<ProgressBar>("tune", "evaluations");
  options.threads = o.threads;
  options.lanes = lane_options(o.simd);
  options.stop = stop.flag();
  options.write = lead;
  if (lead && !o.quiet) options.progress = [bar](const SweepProgress& p) { (*bar)(p); };
  const auto t0 = std::chrono::steady_clock::now();
  const TuneOutcome r = run_tune(spec, dir, "--out", options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.stopped)
    return stop.report(std::to_string(r.ran + r.skipped) + " evaluations finished (" + std::to_string(r.ran) +
                       " in this start); run the same command again to resume");
  if (lead && !o.quiet) print_outcome(spec, r, dir, seconds, resolve_threads(o.threads));
  return kOk;
}

#ifdef SWARMNAV_WITH_MPI
// under mpirun or srun: the evaluations spread over the ranks, rank 0 writes and prints
int tune_over_ranks(const TuneCliOptions& o, const SignalStop& stop) {
  const mpi::Session session;
  TuneOptions options;
  options.spread = mpi::spread_over_ranks(session, o.threads);
  options.agree = mpi::agree_over_ranks(session);
  try {
    return tune_here(o, stop, options, session.rank() == 0);
  } catch (const InputError&) {
    if (session.rank() != 0) return kBadInput;  // every rank failed alike: rank 0 alone says so
    throw;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: rank %d: %s\n", session.rank(), e.what());
    session.abort(kInternalError);  // the others would wait for this rank for ever
  }
}
#endif

int tune(const TuneCliOptions& o, const SignalStop& stop) {
#ifdef SWARMNAV_WITH_MPI
  if (mpi::launched_by_mpi()) return tune_over_ranks(o, stop);
#endif
  return tune_here(o, stop, {}, true);
}
}  // namespace

void add_tune(CLI::App& app, Command& command) {
  auto* cmd = app.add_subcommand("tune", "tune a learner's parameters by GA and Firefly against random search");
  auto o = std::make_shared<TuneCliOptions>();
  cmd->add_option("spec", o->spec, "tuning spec (JSON), e.g. experiments/tune-sarsa.json")->check(kPath)->required();
  cmd->add_option("--out", o->out, "output directory (default results/<tuning name>)")->check(kPath);
  cmd->add_option("--threads", o->threads, "worker threads, 0 for every core (default 0)")->check(CLI::Range(0, 1024));
  add_simd_option(cmd, o->simd);
  cmd->add_flag("--quiet", o->quiet, "print nothing on success (no progress either)");
  cmd->callback([&command, o] { command = [o](const SignalStop& stop) { return tune(*o, stop); }; });
}

}  // namespace swarmnav::cli
