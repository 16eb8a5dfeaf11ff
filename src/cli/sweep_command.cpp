// swarmnav sweep: every job of a sweep spec on a thread pool, resumable, with a progress bar
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/lane_option.hpp"
#include "cli/sweep_progress.hpp"
#include "experiment/parallel.hpp"
#include "experiment/sweep.hpp"
#ifdef SWARMNAV_WITH_MPI
#include "mpi/mpi_sweep.hpp"
#endif

namespace swarmnav::cli {

namespace {
int sweep(const SweepCliOptions& o, const SignalStop& stop) {
#ifdef SWARMNAV_WITH_MPI
  if (mpi::launched_by_mpi()) return sweep_over_ranks(o, stop);
#endif
  // SIGINT or SIGTERM: running jobs are abandoned between attempts, finished ones stay
  const SweepSpec spec = load_sweep(o.spec);
  const std::string dir = output_path(o.out, "results/" + spec.name);
  auto bar = std::make_shared<ProgressBar>();
  SweepOptions options{o.threads, lane_options(o.simd), stop.flag(), nullptr};
  if (!o.quiet) options.progress = [bar](const SweepProgress& p) { (*bar)(p); };
  const auto t0 = std::chrono::steady_clock::now();
  const SweepOutcome r = run_sweep(spec, dir, "--out", options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.stopped)
    return stop.report(std::to_string(r.ran + r.skipped) + " of " + std::to_string(r.total) + " jobs finished (" +
                       std::to_string(r.ran) + " in this start); run the same command again to resume");
  if (!o.quiet)
    std::printf("%s: %d jobs (%d run now, %d finished before) in %s on %d threads; results: %s/jobs/\n",
                spec.name.c_str(), r.total, r.ran, r.skipped, clock_text(seconds).c_str(), resolve_threads(o.threads),
                dir.c_str());
  return kOk;
}
}  // namespace

void add_sweep(CLI::App& app, Command& command) {
  auto* cmd = app.add_subcommand("sweep", "run every job of a sweep spec (worlds x agents x algorithms), resumable");
  auto o = std::make_shared<SweepCliOptions>();
  cmd->add_option("spec", o->spec, "sweep spec (JSON), e.g. experiments/thesis.json")->check(kPath)->required();
  cmd->add_option("--out", o->out, "output directory (default results/<sweep name>)")->check(kPath);
  cmd->add_option("--threads", o->threads, "worker threads, 0 for every core (default 0)")->check(CLI::Range(0, 1024));
  add_simd_option(cmd, o->simd);
  cmd->add_flag("--quiet", o->quiet, "print nothing on success (no progress either)");
  cmd->callback([&command, o] { command = [o](const SignalStop& stop) { return sweep(*o, stop); }; });
}

}  // namespace swarmnav::cli
