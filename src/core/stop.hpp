// cooperative cancellation: long loops poll a flag that someone else sets (the CLI's signal
// handler on SIGINT or SIGTERM) and unwind with Interrupted, before anything is written
#pragma once

#include <atomic>
#include <stdexcept>

namespace swarmnav {

using StopFlag = std::atomic<bool>;

struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};

// a relaxed load: the flag changes once, and a poll a few steps late costs nothing
inline void throw_if_stopped(const StopFlag* stop) {
  if (stop && stop->load(std::memory_order_relaxed)) throw Interrupted();
}

}  // namespace swarmnav
