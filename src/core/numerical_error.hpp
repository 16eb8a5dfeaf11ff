// NumericalError: a value that must stay finite (a Q value, a swarm velocity, a pheromone
// deposit, a robot's pose or velocity) did not. The run stops there rather than write
// results computed from NaN; the message says where (agent or robot, attempt, step).
#pragma once

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace swarmnav {

struct NumericalError : std::runtime_error {
  explicit NumericalError(const std::string& where) : std::runtime_error("numerical error: " + where) {}
};

// `describe()` builds the message only on the (cold) failure path
template <class Describe>
inline void require_finite(double value, Describe&& describe) {
  if (!std::isfinite(value)) [[unlikely]]
    throw NumericalError(describe());
}

// a double for a message: "0.5", "1e+09", "nan", "-inf" (the one formatter of guards and
// parameter checks)
inline std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace swarmnav
