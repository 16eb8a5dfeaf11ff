#include "experiment/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <utility>

#include "experiment/experiment.hpp"
#include "experiment/parallel.hpp"
#include "experiment/validation.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/json_reader.hpp"
#include "io/output_dir.hpp"

namespace swarmnav {

namespace fs = std::filesystem;

namespace {
// a half-written job: a hidden name no job id can have (ids pass the file-name rule); the
// second prefix is what earlier versions staged under
constexpr std::string_view kStagingPrefix = ".swarmnav-staging-", kOldStagingPrefix = ".staging-";

// DIR/sweep.json holds the spec of the sweep in DIR; another spec is refused. DIR/jobs.json
// lists the spec's job ids (the report leaves out folders that are not among them)
std::unique_ptr<OutputDir> claim_dir(const SweepSpec& spec, const std::vector<SweepJob>& jobs, const std::string& dir,
                                     const std::string& flag) {
  auto out = std::make_unique<OutputDir>(dir, flag, OutputKind::sweep,
                                         std::vector<std::string>{"sweep.json", "jobs.json"}, "sweep.json");
  const std::string record = out->file("sweep.json");
  remove_temporaries(dir + "/worlds");
  if (fs::exists(record)) {
    if (json_read::read_text(record) != spec.canonical)
      throw InputError(flag, "",
                       dir +
                           " holds the results of a different sweep (its sweep.json differs from this spec): "
                           "use another --out, or remove it to start over");
  } else {
    // the worlds beside it, so that the directory is whole without the spec (the report draws them)
    std::vector<FileContent> worlds;
    for (std::size_t i = 0; i < spec.worlds.size(); ++i)
      worlds.push_back({dir + "/worlds/" + spec.worlds[i].name + ".json", spec.world_texts[i]});
    fs::create_directories(fs::path(dir) / "worlds");
    write_files_atomic(worlds);
    write_file_atomic(record, spec.canonical);
  }
  std::vector<std::string> ids;
  for (const SweepJob& job : jobs) ids.push_back(job.id);
  write_file_atomic(out->file("jobs.json"), jobs_json(ids));
  out->keep();  // what a sweep has written is its resume, whatever happens next
  return out;
}
}  // namespace

namespace {
using Clock = std::chrono::steady_clock;

// one job of the sweep in flight: its plan, the logs of its units as they finish, and how
// many are still to run (the worker that finishes the last one writes the job); `threads`
// the job's share of the pool, which sizes its units in lanes (ExperimentPlan)
struct PendingJob {
  PendingJob(const SweepSpec& spec, const SweepJob& job, int threads, const StopFlag* stop, const LaneOptions& lanes)
      : def(job),
        params(job_params(spec, job)),
        plan(spec.worlds[job.world], spec.world_files[job.world], params, job_inputs(spec, job), threads,
             {0, stop, lanes}),
        logs(plan.slots()),
        left(plan.units()) {}
  SweepJob def;
  ExperimentParams params;  // before plan: the plan holds a reference to it
  ExperimentPlan plan;
  std::vector<RunLog> logs;
  std::atomic<std::size_t> left;
  std::atomic<bool> started{false}, abandoned{false};
  Clock::time_point start;
};

// runs unit k of a job; false when a stop abandoned it, true when it was the job's last
bool run_unit(PendingJob& job, std::size_t k, const StopFlag* stop) {
  if ((stop && stop->load()) || job.abandoned) return false;
  if (!job.started.exchange(true)) job.start = Clock::now();
  try {
    job.plan.run_unit(k, job.logs);
  } catch (const Interrupted&) {
    job.abandoned = true;
    return false;
  }
  // the last unit's worker sees every other unit's log (the countdown orders them)
  return job.left.fetch_sub(1) == 1;
}

// the job's files, staged whole and then renamed into place: a job exists complete or not
// at all; a stop abandons it where it is (the next start runs it again); false if it did
// (`drives`: the twin's drives so far in the job's world with its agent count, or null)
bool write_job(const SweepSpec& spec, PendingJob& job, const fs::path& root, int threads, const StopFlag* stop,
               DriveCache* drives) {
  const fs::path staging = root / (std::string(kStagingPrefix) + job.def.id);
  try {
    const double wall = std::chrono::duration<double>(Clock::now() - job.start).count();
    const ResultsDoc doc = job.plan.assemble(std::move(job.logs), threads, wall);
    fs::remove_all(staging);
    fs::create_directories(staging);
    write_results(staging.string(), doc);
    // the physical twin: the first runs' final policies (the same seeds) driven by robots
    if (has_twin(spec, job.def)) {
      const WorldDef& world = spec.worlds[job.def.world];
      const ValidationReport twin =
          validate_on_robots(world, spec.world_files[job.def.world], job.params, job_inputs(spec, job.def),
                             spec.twin_rollouts, 1, stop, true, drives);
      write_validation(staging.string(), world, job.params, twin);
    }
  } catch (const Interrupted&) {
    fs::remove_all(staging);
    return false;
  } catch (...) {
    fs::remove_all(staging);  // a failed job leaves nothing behind either
    throw;
  }
  fs::rename(staging, root / job.def.id);
  return true;
}
}  // namespace

void check_sweep(const SweepSpec& spec, int at_once) {
  // an algorithm unknown for its agent count, a world too small: refused before anything runs
  std::vector<std::uint64_t> bytes;
  for (const SweepJob& job : sweep_jobs(spec)) {
    // with fewer jobs than threads a job's runs share the pool: checked at that many threads
    const RunInputs& inputs = job_inputs(spec, job);
    check_experiment(spec.worlds[job.world], spec.world_files[job.world], job_params(spec, job), inputs,
                     std::max(1, at_once), {});
    if (has_twin(spec, job))
      check_validation(spec.worlds[job.world], spec.world_files[job.world], job_params(spec, job), inputs,
                       spec.twin_rollouts, 1);
    bytes.push_back(estimated_bytes(spec.worlds[job.world], job_params(spec, job), 1, {}));
  }
  // the jobs that run at once hold their memory together: the largest of them must fit too
  const std::size_t n = std::min(bytes.size(), static_cast<std::size_t>(std::max(1, at_once)));
  std::partial_sort(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n), bytes.end(), std::greater<>());
  std::uint64_t together = 0;
  for (std::size_t k = 0; k < n; ++k) together += bytes[k];
  if (together > kMaxExperimentBytes)
    throw InputError("--threads", "",
                     "the sweep's " + std::to_string(n) + " largest jobs at once would need about " +
                         std::to_string((together >> 20) + 1) + " MiB, more than the limit of " +
                         std::to_string(kMaxExperimentBytes >> 20) + " MiB (fewer threads, runs, attempts or agents)");
}

SweepState open_sweep(const SweepSpec& spec, const std::string& dir, const std::string& flag, int at_once) {
  check_sweep(spec, at_once);
  SweepState state{sweep_jobs(spec), {}, 0, nullptr};
  state.claim = claim_dir(spec, state.jobs, dir, flag);
  const fs::path root = fs::path(dir) / "jobs";
  fs::create_directories(root);
  // what an earlier start left: finished jobs stay, half-staged ones go
  for (const auto& entry : fs::directory_iterator(root)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with(kStagingPrefix) || name.starts_with(kOldStagingPrefix)) fs::remove_all(entry.path());
  }
  for (std::size_t k = 0; k < state.jobs.size(); ++k) {
    if (fs::exists(root / state.jobs[k].id))
      ++state.skipped;
    else
      state.todo.push_back(k);
  }
  // the likely longest first, so that no long job starts last: a moving goal or moving
  // obstacles keep attempts near the step cap (docs/sweeps.md "Running a sweep"), and more agents take longer
  const auto cost = [&](std::size_t k) {
    const WorldDef& w = spec.worlds[state.jobs[k].world];
    return (w.goal_moves() ? 4 : w.moving_obstacles.empty() ? 1 : 2) * state.jobs[k].agents;
  };
  std::stable_sort(state.todo.begin(), state.todo.end(),
                   [&](std::size_t a, std::size_t b) { return cost(a) > cost(b); });
  return state;
}

SweepDrives::SweepDrives(const SweepSpec& spec, std::span<const SweepJob> jobs) {
  for (const SweepJob& job : jobs)
    if (has_twin(spec, job)) caches_.try_emplace({job.world, job.agents});
}

DriveCache* SweepDrives::of(const SweepJob& job) {
  const auto at = caches_.find({job.world, job.agents});
  return at == caches_.end() ? nullptr : &at->second;
}

bool run_sweep_job(const SweepSpec& spec, const SweepJob& job, const std::string& dir, int threads,
                   const StopFlag* stop, SweepDrives* drives, const LaneOptions& lanes) {
  PendingJob pending(spec, job, threads, stop, lanes);
  const int used = pending.plan.max_threads(threads);
  std::atomic<bool> last{false};
  parallel_for(pending.plan.units(), used, [&](std::size_t k) {
    if (run_unit(pending, k, stop)) last = true;
  });
  return last && write_job(spec, pending, fs::path(dir) / "jobs", used, stop, drives ? drives->of(job) : nullptr);
}

SweepOutcome run_sweep(const SweepSpec& spec, const std::string& dir, const std::string& flag,
                       const SweepOptions& options) {
  const SweepState state = open_sweep(spec, dir, flag, resolve_threads(options.threads));
  const fs::path root = fs::path(dir) / "jobs";
  SweepOutcome outcome;
  outcome.total = static_cast<int>(state.jobs.size());
  outcome.skipped = state.skipped;
  // the pool takes units (one run of one job, or a job's runs in lanes), in that order: the
  // likely longest first, so that what is left for the end is short
  std::vector<std::unique_ptr<PendingJob>> pending;
  std::vector<std::pair<std::size_t, std::size_t>> units;  // (pending job, its unit)
  int threads = resolve_threads(options.threads);
  // with a job for every thread, a job's runs in lanes go in one unit (the fewest idle lanes);
  // with fewer jobs, each job's are split over the threads
  const int share = state.todo.size() >= static_cast<std::size_t>(threads) ? 1 : threads;
  for (std::size_t k : state.todo) {
    pending.push_back(std::make_unique<PendingJob>(spec, state.jobs[k], share, options.stop, options.lanes));
    threads = std::min(threads, pending.back()->plan.max_threads(threads));
    for (std::size_t u = 0; u < pending.back()->plan.units(); ++u) units.emplace_back(pending.size() - 1, u);
  }
  SweepDrives drives(spec, state.jobs);
  std::mutex lock;
  SweepProgress progress{outcome.skipped, outcome.total, outcome.skipped, ""};
  // a unit's results do not depend on the thread that runs it, so the sweep's do not either
  parallel_for(units.size(), threads, [&](std::size_t t) {
    PendingJob& job = *pending[units[t].first];
    if (!run_unit(job, units[t].second, options.stop) ||
        !write_job(spec, job, root, threads, options.stop, drives.of(job.def)))
      return;
    const std::lock_guard<std::mutex> guard(lock);
    ++outcome.ran;
    ++progress.done;
    progress.last = job.def.id;
    if (options.progress) options.progress(progress);
  });
  outcome.stopped = outcome.ran + outcome.skipped < outcome.total;
  return outcome;
}

}  // namespace swarmnav
