// what `swarmnav sweep` and `swarmnav tune` show while they run and when they end, shared by
// the thread-pool and the MPI front ends
#pragma once

#include <chrono>
#include <string>

#include "cli/interrupt.hpp"
#include "experiment/sweep.hpp"

namespace swarmnav::cli {

struct SweepCliOptions {
  std::string spec, out, simd;
  int threads = 0;
  bool quiet = false;
};

// 1m05s, 2h03m
std::string clock_text(double seconds);

// one line per finished job (of `command`: "sweep: 3/60 jobs, ...") on a pipe or file; a bar
// redrawn in place on a terminal
class ProgressBar {
 public:
  explicit ProgressBar(std::string command = "sweep", std::string units = "jobs");
  void operator()(const SweepProgress& p);

 private:
  std::string command_, units_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
};

// the MPI build's sweep (cli/sweep_mpi_command.cpp): under mpirun or srun it replaces the
// thread pool's
int sweep_over_ranks(const SweepCliOptions& o, const SignalStop& stop);

}  // namespace swarmnav::cli
