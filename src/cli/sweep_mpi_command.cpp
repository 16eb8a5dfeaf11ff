// swarmnav sweep under mpirun or srun (the MPI build): the jobs spread over the ranks, the
// progress bar and the closing line on rank 0 only
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/lane_option.hpp"
#include "cli/sweep_progress.hpp"
#include "core/numerical_error.hpp"
#include "experiment/parallel.hpp"
#include "io/input_error.hpp"
#include "io/sweep_json.hpp"
#include "mpi/mpi_sweep.hpp"

namespace swarmnav::cli {

namespace {
std::string per_rank_text(const std::vector<int>& jobs) {
  std::string text;
  for (std::size_t r = 0; r < jobs.size(); ++r) text += (r ? ", " : "") + std::to_string(jobs[r]);
  return text;
}
}  // namespace

int sweep_over_ranks(const SweepCliOptions& o, const SignalStop& stop) {
  const mpi::Session session;
  const bool lead = session.rank() == 0;
  try {
    const SweepSpec spec = load_sweep(o.spec);
    const std::string dir = output_path(o.out, "results/" + spec.name);
    auto bar = std::make_shared<ProgressBar>();
    SweepOptions options{o.threads, lane_options(o.simd), stop.flag(), nullptr};
    if (lead && !o.quiet) options.progress = [bar](const SweepProgress& p) { (*bar)(p); };
    const auto t0 = std::chrono::steady_clock::now();
    const mpi::MpiSweepOutcome r = mpi::run_sweep_mpi(session, spec, dir, "--out", options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r.sweep.stopped) {
      if (!lead) return stop.report("rank " + std::to_string(session.rank()) + " stopped");
      return stop.report(std::to_string(r.sweep.ran + r.sweep.skipped) + " of " + std::to_string(r.sweep.total) +
                         " jobs finished (" + std::to_string(r.sweep.ran) +
                         " in this start); run the same command again to resume");
    }
    if (lead && !o.quiet)
      std::printf(
          "%s: %d jobs (%d run now, %d finished before) in %s on %d ranks x %d threads (jobs per rank: %s); results: "
          "%s/jobs/\n",
          spec.name.c_str(), r.sweep.total, r.sweep.ran, r.sweep.skipped, clock_text(seconds).c_str(), session.size(),
          resolve_threads(o.threads), per_rank_text(r.jobs_by_rank).c_str(), dir.c_str());
    return kOk;
  } catch (const InputError&) {
    // every rank read the same files and failed alike: rank 0 alone says so
    if (!lead) return kBadInput;
    throw;
  } catch (const NumericalError& e) {
    std::fprintf(stderr, "error: rank %d: numerical error: %s\n", session.rank(), e.what());
    session.abort(kNumericalFailure);
  } catch (const std::exception& e) {
    // the others would wait for this rank for ever: end them all
    std::fprintf(stderr, "error: rank %d: %s\n", session.rank(), e.what());
    session.abort(kInternalError);
  }
}

}  // namespace swarmnav::cli
