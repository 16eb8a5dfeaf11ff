#include "mpi/mpi_sweep.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "experiment/parallel.hpp"
#include "io/input_error.hpp"

namespace swarmnav::mpi {

namespace {
constexpr int kAskTag = 1, kJobTag = 2;
constexpr int kNone = -1;       // in a reply: no more jobs; in a request: nothing finished
constexpr int kAbandoned = -2;  // in a request: the last job was abandoned by a stop

// rank 0's list of jobs still to hand out, shared by its own worker and the ranks it serves
class Dispenser {
 public:
  Dispenser(const std::vector<std::size_t>& todo, const StopFlag* stop) : todo_(todo), stop_(stop) {}
  int take() {
    const std::lock_guard<std::mutex> guard(lock_);
    if (closed_ || (stop_ && stop_->load()) || next_ >= todo_.size()) return kNone;
    return static_cast<int>(todo_[next_++]);
  }
  void close() {
    const std::lock_guard<std::mutex> guard(lock_);
    closed_ = true;
  }

 private:
  std::mutex lock_;
  const std::vector<std::size_t>& todo_;
  const StopFlag* stop_;
  std::size_t next_ = 0;
  bool closed_ = false;
};

// one request from any rank, waited for without spinning a core (MPI's blocking receive polls)
MPI_Status next_request(int& finished) {
  MPI_Request request;
  MPI_Irecv(&finished, 1, MPI_INT, MPI_ANY_SOURCE, kAskTag, MPI_COMM_WORLD, &request);
  MPI_Status status;
  for (int done = 0;;) {
    MPI_Test(&request, &done, &status);
    if (done) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}
}  // namespace

bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "MPI_LOCALNRANKS"})
    if (std::getenv(name)) return true;
  return false;
}

Session::Session() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  if (provided < MPI_THREAD_SERIALIZED) {
    MPI_Finalize();
    throw std::runtime_error("this MPI library does not support MPI_THREAD_SERIALIZED");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() { MPI_Finalize(); }

void Session::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);  // MPI_Abort does not return; for the compiler
}

namespace {
// ranks 1..N-1: ask rank 0 for a job, run it whole, say which one finished, ask again
MpiSweepOutcome work(const SweepSpec& spec, const std::vector<SweepJob>& jobs, const std::string& dir,
                     const SweepOptions& options) {
  MpiSweepOutcome outcome;
  outcome.sweep.total = static_cast<int>(jobs.size());
  SweepDrives drives(spec, jobs);  // this rank's: its jobs share the twin's drives
  for (int finished = kNone;;) {
    MPI_Send(&finished, 1, MPI_INT, 0, kAskTag, MPI_COMM_WORLD);
    int job = kNone;
    MPI_Recv(&job, 1, MPI_INT, 0, kJobTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (job == kNone) break;
    finished =
        run_sweep_job(spec, jobs[job], dir, options.threads, options.stop, &drives, options.lanes) ? job : kAbandoned;
    outcome.sweep.ran += finished >= 0;
  }
  outcome.sweep.stopped = options.stop && options.stop->load();
  return outcome;
}

// rank 0: a thread serves the other ranks while this one runs jobs too
MpiSweepOutcome lead(const Session& session, const SweepSpec& spec, const SweepState& state, const std::string& dir,
                     const SweepOptions& options) {
  MpiSweepOutcome outcome;
  outcome.sweep.total = static_cast<int>(state.jobs.size());
  outcome.sweep.skipped = state.skipped;
  outcome.jobs_by_rank.assign(session.size(), 0);
  SweepProgress progress{state.skipped, outcome.sweep.total, state.skipped, ""};
  std::mutex lock;
  const auto finished = [&](int rank, int job) {
    const std::lock_guard<std::mutex> guard(lock);
    ++outcome.jobs_by_rank[rank];
    ++outcome.sweep.ran;
    ++progress.done;
    progress.last = state.jobs[job].id;
    if (options.progress) options.progress(progress);
  };
  Dispenser dispenser(state.todo, options.stop);
  std::jthread serve([&] {
    // until every other rank has been told there is nothing left
    for (int open = session.size() - 1; open > 0;) {
      int done = kNone;
      const MPI_Status from = next_request(done);
      if (done >= 0) finished(from.MPI_SOURCE, done);
      // a rank whose job a stop abandoned is stopping: it gets no other
      int reply = done == kAbandoned ? kNone : dispenser.take();
      MPI_Send(&reply, 1, MPI_INT, from.MPI_SOURCE, kJobTag, MPI_COMM_WORLD);
      open -= reply == kNone;
    }
  });
  // a failure here stops the handing out; the other ranks end their jobs, then it is rethrown
  std::exception_ptr failure;
  try {
    SweepDrives drives(spec, state.jobs);
    for (int job; (job = dispenser.take()) != kNone;)
      if (run_sweep_job(spec, state.jobs[job], dir, options.threads, options.stop, &drives, options.lanes))
        finished(0, job);
  } catch (...) {
    failure = std::current_exception();
    dispenser.close();
  }
  serve.join();
  if (failure) std::rethrow_exception(failure);
  outcome.sweep.stopped = outcome.sweep.ran + outcome.sweep.skipped < outcome.sweep.total;
  return outcome;
}
}  // namespace

MpiSweepOutcome run_sweep_mpi(const Session& session, const SweepSpec& spec, const std::string& dir,
                              const std::string& dir_flag, const SweepOptions& options) {
  // every rank checks the spec alike; rank 0 alone claims DIR, then says whether it could
  check_sweep(spec, resolve_threads(options.threads));
  SweepState state;
  std::exception_ptr refused;
  if (session.rank() == 0) {
    try {
      state = open_sweep(spec, dir, dir_flag, resolve_threads(options.threads));
    } catch (const InputError&) {
      refused = std::current_exception();
    }
  }
  int claimed = refused ? 0 : 1;
  MPI_Bcast(&claimed, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (refused) std::rethrow_exception(refused);
  if (!claimed) throw InputError(dir_flag, "", "rank 0 refused " + dir);
  if (session.rank() == 0) return lead(session, spec, state, dir, options);
  return work(spec, sweep_jobs(spec), dir, options);
}

}  // namespace swarmnav::mpi
