// SIGINT and SIGTERM while a long command runs: the handler only sets a flag, which the
// training loops poll (core/stop.hpp); the command then unwinds before writing anything
#pragma once

#include <string>

#include "core/stop.hpp"

namespace swarmnav::cli {

// installs the handlers for its lifetime; main() makes the one of the process, first (a signal
// handler can reach only static storage, so the flag behind it is the process's one)
class SignalStop {
 public:
  SignalStop();
  ~SignalStop();
  SignalStop(const SignalStop&) = delete;
  SignalStop& operator=(const SignalStop&) = delete;

  const StopFlag* flag() const;
  // throws Interrupted once a signal has arrived (between the phases of a short command)
  void check() const { throw_if_stopped(flag()); }
  // prints "interrupted by SIG...: <what>" on stderr; returns 128 + the signal number
  int report(const std::string& what) const;
};

}  // namespace swarmnav::cli
