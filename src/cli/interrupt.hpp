// SIGINT and SIGTERM while a long command runs: the handler only sets a flag, which the
// training loops poll (core/stop.hpp); the command then unwinds before writing anything
#pragma once

#include <string>

#include "core/stop.hpp"

namespace swarmnav::cli {

// installs the SIGINT and SIGTERM handlers (once); the swarmnav executable calls it from its
// .preinit_array, before any shared library's constructors run, so that a signal while the
// process starts (loading Mesa and Bullet takes tens of milliseconds) is caught too
void install_signal_handlers();

// the handlers for its lifetime (installed if they are not yet); main() makes the one of the
// process (a signal handler can reach only static storage, so the flag behind it is the
// process's one)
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
