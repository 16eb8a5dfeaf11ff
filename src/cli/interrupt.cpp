#include "cli/interrupt.hpp"

#include <csignal>
#include <cstdio>

#include "core/field_error.hpp"

namespace swarmnav::cli {

namespace {
StopFlag stop_requested{false};
volatile std::sig_atomic_t arrived = 0;
struct sigaction previous_int {}, previous_term {};

extern "C" void on_signal(int signo) {
  arrived = signo;
  stop_requested.store(true);
}
}  // namespace

SignalStop::SignalStop() {
  stop_requested.store(false);
  arrived = 0;
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previous_int);
  sigaction(SIGTERM, &action, &previous_term);
}

SignalStop::~SignalStop() {
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}

const StopFlag* SignalStop::flag() const { return &stop_requested; }

int SignalStop::report(const std::string& what) const {
  const int signo = arrived != 0 ? static_cast<int>(arrived) : SIGINT;
  std::fprintf(stderr, "\ninterrupted by %s: %s\n", signo == SIGTERM ? "SIGTERM" : "SIGINT", printable(what).c_str());
  return 128 + signo;
}

}  // namespace swarmnav::cli
