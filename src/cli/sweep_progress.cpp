#include "cli/sweep_progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace swarmnav::cli {

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, s / 60 % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  return buf;
}

ProgressBar::ProgressBar(std::string command, std::string units)
    : command_(std::move(command)),
      units_(std::move(units)),
      terminal_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {}

void ProgressBar::operator()(const SweepProgress& p) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const int ran = p.done - p.skipped;
  const double rate = elapsed > 0 ? ran / elapsed : 0.0;
  const std::string eta = rate > 0 ? clock_text((p.total - p.done) / rate) : "?";
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = p.total ? kWidth * p.done / p.total : kWidth;
    std::fprintf(stderr, "\r[%s%s] %d/%d %s  %.2f/s  ETA %s  %-40.40s", std::string(filled, '#').c_str(),
                 std::string(kWidth - filled, '.').c_str(), p.done, p.total, units_.c_str(), rate, eta.c_str(),
                 p.last.c_str());
    if (p.done == p.total) std::fprintf(stderr, "\n");
  } else {
    std::fprintf(stderr, "%s: %d/%d %s, %.2f %s/s, ETA %s (%s)\n", command_.c_str(), p.done, p.total, units_.c_str(),
                 rate, units_.c_str(), eta.c_str(), p.last.c_str());
  }
  std::fflush(stderr);
}

}  // namespace swarmnav::cli
