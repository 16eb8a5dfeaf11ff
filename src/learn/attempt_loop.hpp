// the attempts of one run with learning carried over: the loop every trainer shares
#pragma once

#include <cstddef>
#include <span>

#include "core/stop.hpp"
#include "learn/run_log.hpp"

namespace swarmnav {

struct NoHook {
  void operator()(int) const {}
};

// calls trainer.attempt(env, k, max_steps, lengths, agent_steps) for k = 0 .. attempts - 1,
// logging the makespans and per-agent lengths, then after(k); throws Interrupted between
// attempts once `stop` is set (an attempt on the cell model takes well under a second)
template <class Trainer, class Env, class After = NoHook>
void run_attempts(Trainer& trainer, Env& env, int agents, int attempts, int max_steps, RunLog& log,
                  const StopFlag* stop = nullptr, After after = {}) {
  log.agents = agents;
  log.makespan.resize(attempts);
  log.agent_length.resize(static_cast<std::size_t>(attempts) * agents);
  for (int k = 0; k < attempts; ++k) {
    throw_if_stopped(stop);
    const std::span<int> lengths(&log.agent_length[static_cast<std::size_t>(k) * agents], agents);
    log.makespan[k] = trainer.attempt(env, k, max_steps, lengths, log.agent_steps);
    after(k);
  }
}

}  // namespace swarmnav
