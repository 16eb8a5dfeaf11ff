// what `swarmnav sweep` shows while it runs and when it ends, shared by the thread-pool and
// the MPI front ends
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

// one line per finished job on a pipe or file; a bar redrawn in place on a terminal
class ProgressBar {
 public:
  ProgressBar();
  void operator()(const SweepProgress& p);

 private:
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
};

// the MPI build's sweep (cli/sweep_mpi_command.cpp): under mpirun or srun it replaces the
// thread pool's
int sweep_over_ranks(const SweepCliOptions& o, const SignalStop& stop);

}  // namespace swarmnav::cli
