// sweeps (docs/sweeps.md "Running a sweep"): every job of a SweepSpec — world x agent count x algorithm (x a
// value of the varied parameter) — run on a thread pool, each job's results written whole
// into DIR/jobs/<id>/ or not at all (staged in a temporary folder, then renamed), so that a
// sweep killed at any moment and started again skips what is finished and ends with the
// same bytes as one that ran through
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/stop.hpp"
#include "experiment/experiment.hpp"
#include "experiment/validation.hpp"
#include "io/output_dir.hpp"
#include "io/sweep_json.hpp"

namespace swarmnav {

struct SweepProgress {
  int done = 0, total = 0, skipped = 0;  // skipped: finished by an earlier start
  std::string last;                      // the job that just finished
};

struct SweepOptions {
  int threads = 0;                                     // 0: every core
  LaneOptions lanes{};                                 // the runs in SIMD lanes (the same bytes every way)
  const StopFlag* stop = nullptr;                      // set: running jobs are abandoned, no new one starts
  std::function<void(const SweepProgress&)> progress;  // after every job, from a worker
};

struct SweepOutcome {
  int total = 0, ran = 0, skipped = 0;
  bool stopped = false;  // `stop` was set before every job had run
};

// the jobs of a sweep in DIR: all of them, those still to run (the likely longest first),
// and how many an earlier start finished
struct SweepState {
  std::vector<SweepJob> jobs;
  std::vector<std::size_t> todo;  // indices into jobs
  int skipped = 0;
  std::unique_ptr<OutputDir> claim;  // DIR, held (and locked) while the sweep runs
};

// every job checked against its world and parameters (InputError) before anything runs, and
// the memory of the `at_once` largest jobs together (jobs that run side by side; InputError
// naming --threads)
void check_sweep(const SweepSpec& spec, int at_once = 1);
// check_sweep, then claims DIR (refusing a DIR that holds another sweep, InputError naming
// `dir_flag`), clears what an interrupted start left half-staged, and lists what is left
SweepState open_sweep(const SweepSpec& spec, const std::string& dir, const std::string& dir_flag, int at_once = 1);
// the twin's drives, shared by the jobs of a world and agent count (they differ only in the
// learner: the robot, seed and step cap are the sweep's; studies have no twin). Made for a
// list of jobs at once, so that jobs on several threads only look their cache up
class SweepDrives {
 public:
  SweepDrives(const SweepSpec& spec, std::span<const SweepJob> jobs);
  DriveCache* of(const SweepJob& job);  // null for a job without the twin

 private:
  std::map<std::pair<int, int>, DriveCache> caches_;  // by (world, agents)
};

// one job whole, its runs on `threads` threads, written into DIR/jobs/<id> (staged, then
// renamed); false when `stop` abandoned it (nothing written). The MPI sweep's unit of work
// (`drives`: the twin's drives of the jobs run before, or null)
bool run_sweep_job(const SweepSpec& spec, const SweepJob& job, const std::string& dir, int threads,
                   const StopFlag* stop, SweepDrives* drives = nullptr, const LaneOptions& lanes = {});

// refuses a DIR that holds a different sweep (InputError naming `dir_flag`), records the spec
// in DIR/sweep.json, then runs every job not yet finished
SweepOutcome run_sweep(const SweepSpec& spec, const std::string& dir, const std::string& dir_flag,
                       const SweepOptions& options);

}  // namespace swarmnav
