// swarmnav sweep: every job of a sweep spec on a thread pool, resumable, with a progress bar
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "experiment/parallel.hpp"
#include "experiment/sweep.hpp"

namespace swarmnav::cli {

namespace {
struct SweepOptionsCli {
  std::string spec, out;
  int threads = 0;
  bool quiet = false;
};

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, s / 60 % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  return buf;
}

// one line per finished job on a pipe or file; a bar redrawn in place on a terminal
class ProgressBar {
 public:
  ProgressBar() : terminal_(isatty(STDERR_FILENO) != 0), start_(std::chrono::steady_clock::now()) {}
  void operator()(const SweepProgress& p) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const int ran = p.done - p.skipped;
    const double rate = elapsed > 0 ? ran / elapsed : 0.0;
    const std::string eta = rate > 0 ? clock_text((p.total - p.done) / rate) : "?";
    if (terminal_) {
      constexpr int kWidth = 30;
      const int filled = p.total ? kWidth * p.done / p.total : kWidth;
      std::fprintf(stderr, "\r[%s%s] %d/%d jobs  %.2f/s  ETA %s  %-40.40s", std::string(filled, '#').c_str(),
                   std::string(kWidth - filled, '.').c_str(), p.done, p.total, rate, eta.c_str(), p.last.c_str());
      if (p.done == p.total) std::fprintf(stderr, "\n");
    } else {
      std::fprintf(stderr, "sweep: %d/%d jobs, %.2f jobs/s, ETA %s (%s)\n", p.done, p.total, rate, eta.c_str(), p.last.c_str());
    }
    std::fflush(stderr);
  }

 private:
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
};

int sweep(const SweepOptionsCli& o) {
  // SIGINT or SIGTERM: running jobs are abandoned between attempts, finished ones stay (set
  // first, so that a signal while the spec and its worlds load is a clean stop too)
  const SignalStop stop;
  const SweepSpec spec = load_sweep(o.spec);
  const std::string dir = o.out.empty() ? "results/" + spec.name : o.out;
  auto bar = std::make_shared<ProgressBar>();
  SweepOptions options{o.threads, stop.flag(), nullptr};
  if (!o.quiet) options.progress = [bar](const SweepProgress& p) { (*bar)(p); };
  const auto t0 = std::chrono::steady_clock::now();
  const SweepOutcome r = run_sweep(spec, dir, "--out", options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.stopped)
    return stop.report(std::to_string(r.ran + r.skipped) + " of " + std::to_string(r.total) + " jobs finished (" +
                       std::to_string(r.ran) + " in this start); run the same command again to resume");
  if (!o.quiet)
    std::printf("%s: %d jobs (%d run now, %d finished before) in %s on %d threads; results: %s/jobs/\n", spec.name.c_str(), r.total,
                r.ran, r.skipped, clock_text(seconds).c_str(), resolve_threads(o.threads), dir.c_str());
  return kOk;
}
}  // namespace

void add_sweep(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("sweep", "run every job of a sweep spec (worlds x agents x algorithms), resumable");
  auto o = std::make_shared<SweepOptionsCli>();
  cmd->add_option("spec", o->spec, "sweep spec (JSON), e.g. experiments/thesis.json")->required();
  cmd->add_option("--out", o->out, "output directory (default results/<sweep name>)");
  cmd->add_option("--threads", o->threads, "worker threads, 0 for every core (default 0)")->check(CLI::Range(0, 1024));
  cmd->add_flag("--quiet", o->quiet, "print nothing on success (no progress either)");
  cmd->callback([&action, o] { action = [o] { return sweep(*o); }; });
}

}  // namespace swarmnav::cli
