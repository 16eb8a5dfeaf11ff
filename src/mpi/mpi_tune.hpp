// a tuning over MPI ranks (docs/tuning.md "Over MPI ranks"): every rank runs the same
// optimisers; each round's evaluations are dealt out round robin (a round's evaluations cost
// about the same), each rank computes its share on its own threads, and the values are summed
// into every rank (each value computed once, the others adding zeros: exact), so that every
// rank's optimisers are told the same values and stay in step
#pragma once

#include "experiment/tuning.hpp"
#include "mpi/mpi_sweep.hpp"

namespace swarmnav::mpi {

// the Spread of TuneOptions over the ranks of `session`; an interrupt on any rank stops every
// rank (Interrupted) at the round's end
Spread spread_over_ranks(const Session& session, int threads);

// TuneOptions::agree over the ranks: true when every rank passed
std::function<bool(bool)> agree_over_ranks(const Session& session);

}  // namespace swarmnav::mpi
